#include "wns/pdr/step_features.hpp"

#include <gtest/gtest.h>

namespace wns::pdr {
namespace {

TEST(FeatureAccumulator, ComputesVarianceAndPeakToPeakOfTheWindow) {
  FeatureAccumulator acc;
  for (double a : {1.0, -1.0, 3.0, -3.0}) acc.add(a);
  const StepFeatures f = acc.features(0.5);
  EXPECT_DOUBLE_EQ(f.frequency_hz, 2.0);
  EXPECT_DOUBLE_EQ(f.variance_m2ps4, 5.0);
  EXPECT_DOUBLE_EQ(f.peak_to_peak_mps2, 6.0);
}

TEST(FeatureAccumulator, IsEmptyAfterReset) {
  FeatureAccumulator acc;
  acc.add(2.0);
  acc.reset();
  EXPECT_EQ(acc.count(), 0u);
  EXPECT_DOUBLE_EQ(acc.features(0.0).peak_to_peak_mps2, 0.0);
  EXPECT_DOUBLE_EQ(acc.features(0.0).frequency_hz, 0.0);
}

}  // namespace
}  // namespace wns::pdr

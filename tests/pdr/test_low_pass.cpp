#include "wns/pdr/low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wns::pdr {
namespace {

TEST(FirstOrderLowPass, StartsAtTheFirstInput) {
  FirstOrderLowPass<double> lp(1.0);
  EXPECT_DOUBLE_EQ(lp.update(5.0, 0.01), 5.0);
}

TEST(FirstOrderLowPass, StepResponseReachesOneMinusInverseEAfterOneTimeConstant) {
  FirstOrderLowPass<double> lp(1.0);
  lp.update(0.0, 0.0);
  const double dt = 1e-4;
  const int n = static_cast<int>(std::round(lp.time_constant_s() / dt));
  for (int i = 0; i < n; ++i) lp.update(1.0, dt);
  EXPECT_NEAR(lp.value(), 1.0 - std::exp(-1.0), 1e-3);
}

TEST(FirstOrderLowPass, UnevenSpacingGivesTheSameResponseAsEvenSpacing) {
  FirstOrderLowPass<double> even(2.0), uneven(2.0);
  even.update(0.0, 0.0);
  uneven.update(0.0, 0.0);
  for (int i = 0; i < 1000; ++i) even.update(1.0, 0.001);
  for (int i = 0; i < 500; ++i) {
    uneven.update(1.0, 0.0005);
    uneven.update(1.0, 0.0015);
  }
  EXPECT_NEAR(even.value(), uneven.value(), 2e-3);
}

double steady_state_gain(double signal_hz, double cutoff_hz) {
  SecondOrderLowPass<double> lp(cutoff_hz);
  const double dt = 1e-4;
  double peak = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = lp.update(std::sin(2.0 * kPi * signal_hz * i * dt), dt);
    if (i > 150000) peak = std::max(peak, std::abs(y));
  }
  return peak;
}

TEST(SecondOrderLowPass, HalvesTheAmplitudeAtTheCutoff) { EXPECT_NEAR(steady_state_gain(3.0, 3.0), 0.5, 0.01); }

TEST(SecondOrderLowPass, PassesWalkingAndStopsVibration) {
  EXPECT_GT(steady_state_gain(1.0, 3.0), 0.85);
  EXPECT_LT(steady_state_gain(30.0, 3.0), 0.011);
}

}  // namespace
}  // namespace wns::pdr

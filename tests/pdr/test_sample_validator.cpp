#include "wns/pdr/sample_validator.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wns::pdr {
namespace {

ImuSample at(double t, double az = 9.81) {
  ImuSample s;
  s.t_s = t;
  s.accel_mps2 = Eigen::Vector3d(0, 0, az);
  return s;
}

TEST(SampleValidator, AcceptsIncreasingTimes) {
  SampleValidator v;
  EXPECT_EQ(v.check(at(0.0)), SampleVerdict::kAccepted);
  EXPECT_EQ(v.check(at(0.01)), SampleVerdict::kAccepted);
  EXPECT_EQ(v.counters().accepted(), 2u);
  EXPECT_EQ(v.counters().dropped(), 0u);
}

TEST(SampleValidator, DropsDuplicatedAndBackwardsTimesAndRecovers) {
  SampleValidator v;
  v.check(at(1.0));
  EXPECT_EQ(v.check(at(1.0)), SampleVerdict::kDuplicateTime);
  EXPECT_EQ(v.check(at(0.5)), SampleVerdict::kBackwardsTime);
  EXPECT_EQ(v.check(at(1.01)), SampleVerdict::kAccepted);
  EXPECT_EQ(v.counters().dropped(), 2u);
}

TEST(SampleValidator, DropsNonFiniteValues) {
  SampleValidator v;
  EXPECT_EQ(v.check(at(0.0, std::numeric_limits<double>::quiet_NaN())), SampleVerdict::kNonFinite);
  ImuSample s = at(0.1);
  s.has_gyro = true;
  s.gyro_radps = Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0);
  EXPECT_EQ(v.check(s), SampleVerdict::kNonFinite);
  EXPECT_EQ(v.check(at(std::numeric_limits<double>::quiet_NaN())), SampleVerdict::kNonFinite);
  EXPECT_EQ(v.check(at(0.2)), SampleVerdict::kAccepted);
}

TEST(SampleValidator, DropsSaturatedSensors) {
  SampleValidator v;
  EXPECT_EQ(v.check(at(0.0, 160.0)), SampleVerdict::kSaturated);
  ImuSample s = at(0.1);
  s.has_gyro = true;
  s.gyro_radps = Eigen::Vector3d(0, 0, -40.0);
  EXPECT_EQ(v.check(s), SampleVerdict::kSaturated);
}

TEST(SampleValidator, ReportsGapsButKeepsTheSample) {
  SampleValidator v;
  v.check(at(0.0));
  EXPECT_EQ(v.check(at(2.0)), SampleVerdict::kAcceptedAfterGap);
  EXPECT_TRUE(is_accepted(SampleVerdict::kAcceptedAfterGap));
  EXPECT_EQ(v.counters().gaps(), 1u);
  EXPECT_EQ(v.counters().accepted(), 2u);
}

TEST(SampleValidator, NamesEveryVerdict) {
  for (int i = 0; i < static_cast<int>(SampleVerdict::kCount); ++i)
    EXPECT_STRNE(to_string(static_cast<SampleVerdict>(i)), "unknown");
}

}  // namespace
}  // namespace wns::pdr

#include "wns/pdr/front_end.hpp"
#include "wns/pdr/imu_synthesis.hpp"
#include "wns/pdr/tilt.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace wns::pdr {
namespace {

Eigen::Matrix3d tilted_mounting() {
  return (Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

TEST(TiltCompensator, FindsUpInATiltedSensorAtRest) {
  const Eigen::Matrix3d R = tilted_mounting();
  TiltCompensator tilt;
  const Eigen::Vector3d f = R * Eigen::Vector3d(0, 0, -kStandardGravity_mps2);
  for (int i = 0; i < 1000; ++i) EXPECT_NEAR(tilt.update(f, 0.01), 0.0, 1e-9);
  EXPECT_TRUE(tilt.up().isApprox(R * Eigen::Vector3d(0, 0, -1), 1e-9));
}

TEST(TiltCompensator, VerticalAccelerationOfARotatedSignalMatchesTheLevelOne) {
  const Eigen::Matrix3d R = tilted_mounting();
  TiltCompensator level, tilted;
  double max_diff = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.01;
    const Eigen::Vector3d f_b(0.5 * std::sin(2 * kPi * 2 * t), 0.3 * std::sin(kPi * 2 * t),
                              -kStandardGravity_mps2 - 1.5 * std::cos(2 * kPi * 2 * t));
    const double a_level = level.update(f_b, 0.01);
    const double a_tilted = tilted.update(R * f_b, 0.01);
    if (i > 500) max_diff = std::max(max_diff, std::abs(a_level - a_tilted));
  }
  EXPECT_LT(max_diff, 1e-9);
}

TEST(TiltCompensator, YawRateAboutDownIsTheBodyZRateWhateverTheMounting) {
  const Eigen::Matrix3d R = tilted_mounting();
  TiltCompensator tilt;
  for (int i = 0; i < 500; ++i) tilt.update(R * Eigen::Vector3d(0, 0, -kStandardGravity_mps2), 0.01);
  EXPECT_NEAR(tilt.yaw_rate_down_radps(R * Eigen::Vector3d(0.02, -0.01, 0.3)), 0.3, 1e-9);
}

TEST(HeadingIntegrator, IntegratesAConstantRateExactly) {
  HeadingIntegrator h;
  for (int i = 0; i <= 100; ++i) h.update(i * 0.01, 0.5);
  EXPECT_NEAR(h.heading_rad(), 0.5, 1e-12);
}

TEST(HeadingIntegrator, DoesNotIntegrateAcrossAGap) {
  HeadingIntegrator h(0.5);
  h.update(0.0, 1.0);
  h.update(0.1, 1.0);
  h.update(5.0, 1.0);
  EXPECT_NEAR(h.heading_rad(), 0.1, 1e-12);
  EXPECT_EQ(h.gaps(), 1u);
}

TEST(FrontEnd, HeadingIncrementsOfATiltedSensorAddUpToTheTurns) {
  std::vector<SynthesisStep> steps;
  double t = 0.0, heading = 0.0;
  for (int k = 0; k < 60; ++k) {
    t += 0.5;
    if (k >= 20 && k < 30) heading += kPi / 2 / 10;  // 90 deg right over 10 steps
    if (k >= 40 && k < 45) heading -= kPi / 4 / 5;   // 45 deg left over 5 steps
    steps.push_back({t, 2.0, 0.7, heading});
  }
  SynthesisOptions o;
  o.sensor_from_body = tilted_mounting();
  o.gyro_noise_radps = 0.0;
  const std::vector<ImuSample> samples = synthesize_imu(steps, o);
  const WeinbergModel model;
  FrontEnd fe(FrontEndOptions{}, model);
  for (const ImuSample& s : samples) fe.process(s);
  fe.finish();
  // The first step fades in and may stay below the threshold.
  ASSERT_NEAR(static_cast<double>(fe.steps().size()), static_cast<double>(steps.size()), 1.0);
  double sum = 0.0;
  for (const StepRecord& r : fe.steps()) sum += r.event.heading_increment_rad;
  EXPECT_NEAR(sum, fe.steps().back().heading_rad, 1e-12);
  EXPECT_NEAR(sum, kPi / 4, 0.01);
  EXPECT_NEAR(fe.heading_rad(), kPi / 4, 0.01);
}

}  // namespace
}  // namespace wns::pdr

#include "wns/pdr/step_detector.hpp"

#include "wns/pdr/low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace wns::pdr {
namespace {

/// Feeds a signal sampled at 100 Hz; returns the released steps.
template <typename Signal>
std::vector<DetectedStep> run(Signal signal, double duration_s, const DetectorOptions& o = {}) {
  StepDetector d(o);
  std::vector<DetectedStep> out;
  for (int i = 0; i * 0.01 < duration_s; ++i) d.update(i * 0.01, signal(i * 0.01), 0.0, out);
  d.finish();
  return out;
}

TEST(StepDetector, CountsOneStepPerPeriodOfAWalkingPattern) {
  const auto steps = run([](double t) { return 2.0 * std::cos(2 * kPi * 2.0 * t); }, 10.0);
  EXPECT_NEAR(static_cast<double>(steps.size()), 20.0, 1.0);
  for (const DetectedStep& s : steps) EXPECT_NEAR(s.features.frequency_hz, 2.0, 0.05);
}

TEST(StepDetector, FollowsSlowAndFastWalking) {
  for (double f : {0.9, 1.2, 1.8, 2.5, 2.9}) {
    const auto steps = run([f](double t) { return 1.5 * std::cos(2 * kPi * f * t); }, 20.0);
    EXPECT_NEAR(static_cast<double>(steps.size()), 20.0 * f, 1.5) << f << " Hz";
  }
}

TEST(StepDetector, HoldsStepsUntilTheBoutIsConfirmedThenReleasesThemAll) {
  DetectorOptions o;
  StepDetector d(o);
  std::vector<DetectedStep> out;
  std::size_t released_at_peak = 0;
  for (int i = 0; i < 1000; ++i) {
    const double t = i * 0.01;
    d.update(t, 2.0 * std::cos(2 * kPi * 2.0 * (t - 0.25)), 0.0, out);
    if (out.size() > 0 && released_at_peak == 0) released_at_peak = out.size();
  }
  EXPECT_EQ(released_at_peak, o.steps_to_confirm);
  EXPECT_TRUE(out.front().first_of_bout);
  EXPECT_FALSE(out.back().first_of_bout);
}

TEST(StepDetector, CountsNothingWhileStandingStill) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.03);
  EXPECT_TRUE(run([&](double) { return noise(rng); }, 60.0).empty());
}

TEST(StepDetector, CountsNothingWhenShuffling) {
  // Small irregular weight shifts well below a step's acceleration.
  EXPECT_TRUE(run([](double t) { return 0.2 * std::sin(2 * kPi * 1.7 * t) * std::sin(2 * kPi * 0.3 * t); }, 30.0)
                  .empty());
}

TEST(StepDetector, CountsNothingWhenTheDeviceIsSetDown) {
  // One hard knock and its ringing, then rest.
  const auto steps = run([](double t) { return t > 1.0 ? 8.0 * std::exp(-(t - 1.0) * 6.0) * std::cos(2 * kPi * 4 * t) : 0.0; },
                         10.0);
  EXPECT_TRUE(steps.empty());
}

TEST(StepDetector, IgnoresVibrationFasterThanWalking) {
  EXPECT_LE(run([](double t) { return 2.0 * std::cos(2 * kPi * 6.0 * t); }, 10.0).size(), 30u);
}

TEST(StepDetector, RecoversAfterAPause) {
  const auto steps = run([](double t) { return (t < 10.0 || t > 15.0) ? 2.0 * std::cos(2 * kPi * 2.0 * t) : 0.0; },
                         25.0);
  EXPECT_NEAR(static_cast<double>(steps.size()), 40.0, 2.0);
  int bouts = 0;
  for (const DetectedStep& s : steps) bouts += s.first_of_bout ? 1 : 0;
  EXPECT_EQ(bouts, 2);
}

TEST(StepDetector, CarriesTheHeadingOfThePeak) {
  StepDetector d;
  std::vector<DetectedStep> out;
  for (int i = 0; i < 1000; ++i) d.update(i * 0.01, 2.0 * std::cos(2 * kPi * 2.0 * i * 0.01), i * 0.001, out);
  ASSERT_FALSE(out.empty());
  for (const DetectedStep& s : out) EXPECT_NEAR(s.heading_rad, s.t_s * 0.1, 1e-9);
}

}  // namespace
}  // namespace wns::pdr

#include "wns/pdr/step_detector.hpp"

#include "wns/pdr/low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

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
  EXPECT_TRUE(
      run([](double t) { return 0.2 * std::sin(2 * kPi * 1.7 * t) * std::sin(2 * kPi * 0.3 * t); }, 30.0).empty());
}

TEST(StepDetector, CountsNothingWhenTheDeviceIsSetDown) {
  // One hard knock and its ringing, then rest.
  const auto steps =
      run([](double t) { return t > 1.0 ? 8.0 * std::exp(-(t - 1.0) * 6.0) * std::cos(2 * kPi * 4 * t) : 0.0; }, 10.0);
  EXPECT_TRUE(steps.empty());
}

TEST(StepDetector, IgnoresVibrationFasterThanWalking) {
  EXPECT_LE(run([](double t) { return 2.0 * std::cos(2 * kPi * 6.0 * t); }, 10.0).size(), 30u);
}

TEST(StepDetector, RecoversAfterAPause) {
  const auto steps =
      run([](double t) { return (t < 10.0 || t > 15.0) ? 2.0 * std::cos(2 * kPi * 2.0 * t) : 0.0; }, 25.0);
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

TEST(StepDetector, ValidationNamesTheBadField) {
  EXPECT_TRUE(validate(DetectorOptions{}).empty());
  DetectorOptions o;
  o.noise_floor_mps2 = 0.5;  // above the start floor
  EXPECT_NE(validate(o).find("noise_floor_mps2"), std::string::npos) << validate(o);
  o = DetectorOptions{};
  o.fill_tolerance = 0.6;
  EXPECT_NE(validate(o).find("fill_tolerance"), std::string::npos) << validate(o);
}

/// A held device's walk: 2 Hz steps whose peaks alternate between strong and
/// weak (the hand swings at the stride rate), the weak ones below the start floor.
double held_walk(double t, double strong_mps2, double weak_mps2) {
  const int period = static_cast<int>(std::floor(2.0 * t + 0.25));
  return (period % 2 == 0 ? strong_mps2 : weak_mps2) * std::cos(2 * kPi * 2.0 * t);
}

TEST(StepDetector, CountsTheWeakStepsOfAHeldDeviceOnceTheWalkIsEstablished) {
  const auto walk = [](double t) { return held_walk(t, 0.6, 0.28); };
  const auto adaptive = run(walk, 20.0);
  // 40 steps; the weak ones of the first four strides come before the bout is confirmed.
  EXPECT_NEAR(static_cast<double>(adaptive.size()), 40.0, 4.0);
  // The same signal with the floor held at the start floor counts only the strong steps.
  DetectorOptions fixed;
  fixed.noise_floor_mps2 = fixed.start_floor_mps2;
  fixed.max_filled_steps = 0;
  EXPECT_NEAR(static_cast<double>(run(walk, 20.0, fixed).size()), 20.0, 1.0);
}

TEST(StepDetector, FillsAStepMissedInsideAWalkAndMarksIt) {
  // Every sixth step of a 2 Hz walk is too weak to cross the threshold.
  const auto walk = [](double t) {
    const int period = static_cast<int>(std::floor(2.0 * t + 0.25));
    return (period % 6 == 5 ? 0.15 : 1.0) * std::cos(2 * kPi * 2.0 * t);
  };
  StepDetector d;
  std::vector<DetectedStep> out;
  for (int i = 0; i * 0.01 < 30.0; ++i) d.update(i * 0.01, walk(i * 0.01), 0.0, out);
  d.finish();
  EXPECT_NEAR(static_cast<double>(out.size()), 60.0, 1.0);
  EXPECT_GE(d.counters().filled, 9u);
  for (const DetectedStep& s : out) {
    if (!s.filled) continue;
    EXPECT_DOUBLE_EQ(s.quality, DetectorOptions{}.filled_quality);
    // At the weak step's peak, a multiple of 0.5 s.
    EXPECT_NEAR(s.t_s, 0.5 * std::round(2.0 * s.t_s), 0.03) << s.t_s;
    EXPECT_NEAR(s.features.frequency_hz, 2.0, 0.1);
  }
}

TEST(StepDetector, DoesNotFillAStandstillInsideAWalk) {
  // Two periods of standing between two steps: the interval has three periods
  // but only a third of a step's energy.
  const auto walk = [](double t) { return (t > 10.25 && t < 11.25) ? 0.0 : std::cos(2 * kPi * 2.0 * t); };
  StepDetector d;
  std::vector<DetectedStep> out;
  for (int i = 0; i * 0.01 < 20.0; ++i) d.update(i * 0.01, walk(i * 0.01), 0.0, out);
  d.finish();
  EXPECT_EQ(d.counters().filled, 0u);
  EXPECT_NEAR(static_cast<double>(out.size()), 38.0, 1.0);
}

TEST(StepDetector, CountsNothingWhileStandingStillWithNoiseAtTheNoiseFloor) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, DetectorOptions{}.noise_floor_mps2);
  // White noise of the floor's size, low-passed at 3 Hz as the front end does.
  SecondOrderLowPass<double> lp(3.0);
  EXPECT_TRUE(run([&](double) { return lp.update(noise(rng), 0.01); }, 120.0).empty());
}

TEST(StepDetector, CountsNothingWhenShufflingSlowlyWithIrregularWeightShifts) {
  // Weight shifts of 0.2-0.6 m/s^2 every 0.7-2.5 s, at random: some cross the
  // start floor, none in a rhythm that starts a bout.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> gap(0.7, 2.5), height(0.2, 0.6);
  std::vector<std::pair<double, double>> shifts;
  for (double t = 1.0; t < 120.0; t += gap(rng)) shifts.emplace_back(t, height(rng));
  const auto signal = [&](double t) {
    double a = 0.0;
    for (const auto& [t0, h] : shifts)
      if (std::abs(t - t0) < 0.3) a += h * std::cos(kPi * (t - t0) / 0.6) * std::cos(kPi * (t - t0) / 0.6);
    return a - 0.1;
  };
  EXPECT_LE(run(signal, 120.0).size(), 1u);
}

TEST(StepDetector, CountsNothingWhenShufflingInPlaceBelowTheStartFloor) {
  // Small regular shifts in place at 1 Hz, 0.25 m/s^2: a rhythm, but below the
  // start floor, so no bout starts and the walk floor never applies.
  EXPECT_TRUE(run([](double t) { return 0.25 * std::cos(2 * kPi * 1.0 * t); }, 60.0).empty());
}

}  // namespace
}  // namespace wns::pdr

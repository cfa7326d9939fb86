#include "wns/pdr/front_end.hpp"
#include "wns/pdr/imu_synthesis.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wns::pdr {
namespace {

/// The paper's simulation A: five legs of 100 steps, headings 0, 90, 180,
/// 90, 0 deg, five parts of 20 steps at 1.4 ... 2.2 Hz and 0.5 ... 0.8 m.
std::vector<SynthesisStep> paper_a_steps() {
  const double freq[5] = {1.4, 1.6, 1.8, 2.0, 2.2};
  const double len[5] = {0.5, 0.55, 0.6, 0.75, 0.8};
  const double heading_deg[5] = {0, 90, 180, 90, 0};
  std::vector<SynthesisStep> steps;
  double t = 0.0;
  for (int leg = 0; leg < 5; ++leg)
    for (int k = 0; k < 100; ++k) {
      const int part = k / 20;
      t += 1.0 / freq[part];
      steps.push_back({t, freq[part], len[part], heading_deg[leg] * kPi / 180.0});
    }
  return steps;
}

TEST(ImuSynthesis, StandsStillBeforeAndAfterTheWalk) {
  SynthesisOptions o;
  o.accel_noise_mps2 = 0.0;
  o.gyro_noise_radps = 0.0;
  const auto samples = synthesize_imu(paper_a_steps(), o);
  ASSERT_FALSE(samples.empty());
  EXPECT_TRUE(samples.front().accel_mps2.isApprox(Eigen::Vector3d(0, 0, -kStandardGravity_mps2)));
  EXPECT_TRUE(samples.back().accel_mps2.isApprox(Eigen::Vector3d(0, 0, -kStandardGravity_mps2)));
  EXPECT_NEAR(samples[1].t_s - samples[0].t_s, 0.01, 1e-12);
}

TEST(ImuSynthesis, GyroCarriesTheTurnsAndTheBias) {
  SynthesisOptions o;
  o.gyro_noise_radps = 0.0;
  o.gyro_bias_z_radps = 0.001;
  const auto steps = paper_a_steps();
  const auto samples = synthesize_imu(steps, o);
  double heading = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i)
    heading += samples[i].gyro_radps.z() * (samples[i].t_s - samples[i - 1].t_s);
  const double duration = samples.back().t_s - samples.front().t_s;
  EXPECT_NEAR(heading, 0.001 * duration, 0.05);  // rectangle rule; the turns cancel: 0 -> 90 -> 180 -> 90 -> 0
}

TEST(ImuSynthesis, FrontEndRecoversStepsFrequencyAndHeadingOfPaperA) {
  SynthesisOptions o;
  o.gyro_bias_z_radps = 0.1 * kPi / 180.0;
  const auto steps = paper_a_steps();
  const WeinbergModel model(o.weinberg_k);
  FrontEnd fe(FrontEndOptions{}, model);
  const std::vector<ImuSample> samples = synthesize_imu(steps, o);
  for (const ImuSample& s : samples) fe.process(s);
  fe.finish();
  // About one step is lost at each of the four abrupt leg changes
  // (0.8 m at 2.2 Hz straight to 0.5 m at 1.4 Hz) while the threshold adapts.
  ASSERT_NEAR(static_cast<double>(fe.steps().size()), 500.0, 8.0);
  const auto& out = fe.steps();
  // Frequency of the middle of every part; length up to one common scale
  // (Weinberg on the low-passed signal reads low; calibration removes a scale).
  const double f_true[5] = {1.4, 1.6, 1.8, 2.0, 2.2};
  const double l_true[5] = {0.5, 0.55, 0.6, 0.75, 0.8};
  std::vector<double> ratio;
  for (std::size_t k = 10; k < out.size() && k < 490; k += 20) {
    const std::size_t part = (k % 100) / 20;
    EXPECT_NEAR(out[k].event.frequency_hz, f_true[part], 0.05) << k;
    ratio.push_back(out[k].event.length_m / l_true[part]);
  }
  double mean_ratio = 0.0;
  for (double r : ratio) mean_ratio += r / static_cast<double>(ratio.size());
  for (double r : ratio) EXPECT_NEAR(r, mean_ratio, 0.1 * mean_ratio);
  // Heading after the first turn, with the bias integrated since the start (not removed).
  const double drift = o.gyro_bias_z_radps * (out[150].event.t_s - samples.front().t_s);
  EXPECT_NEAR(out[150].heading_rad, kPi / 2 + drift, 0.03);
}

}  // namespace
}  // namespace wns::pdr

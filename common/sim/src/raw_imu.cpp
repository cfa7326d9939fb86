#include "wns/sim/raw_imu.hpp"

#include "wns/pdr/front_end.hpp"
#include "wns/pdr/imu_synthesis.hpp"

#include <algorithm>
#include <cmath>

namespace wns::sim {

namespace {

std::vector<pdr::StepRecord> detect(const Scenario& s, const RunData& run, int run_index, double k, double accel_noise,
                                    const pdr::StepUncertaintyModel& uncertainty = {}) {
  std::vector<pdr::SynthesisStep> steps;
  for (const TruthStep& t : run.truth) steps.push_back({t.t_s, t.frequency_hz, t.length_m, t.heading_rad});
  pdr::SynthesisOptions o;
  o.rate_hz = s.errors.gyro_rate_hz;
  o.weinberg_k = 0.48;  // the walker's own gait; the front end's k is the model under test
  o.accel_noise_mps2 = accel_noise;
  o.gyro_noise_radps = s.errors.gyro_white_noise_dps_rthz * nav::kDegToRad * std::sqrt(s.errors.gyro_rate_hz);
  o.gyro_bias_z_radps = run.gyro_bias_radps;
  o.standing_before_s = 0.0;
  o.seed = static_cast<unsigned>(1000003u * static_cast<unsigned>(run_index) + 17u);
  std::vector<pdr::ImuSample> samples = pdr::synthesize_imu(steps, o);
  const pdr::WeinbergModel model(k);
  pdr::FrontEndOptions fo;
  fo.uncertainty = uncertainty;
  pdr::FrontEnd fe(fo, model);
  for (const pdr::ImuSample& x : samples) fe.process(x);
  fe.finish();
  return fe.take_steps();
}

template <class F>
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double at, F fallback) {
  auto it = std::lower_bound(t.begin(), t.end(), at);
  if (it == t.begin() || it == t.end()) return fallback();
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double f = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return v[i - 1] + f * (v[i] - v[i - 1]);
}

}  // namespace

RunData with_front_end_steps(const Scenario& s, const RunData& run, int run_index, const RawImuOptions& options) {
  const std::vector<pdr::StepRecord> detected =
      detect(s, run, run_index, options.weinberg_k, options.accel_noise_mps2, options.uncertainty);
  RunData out = run;
  out.steps.clear();
  out.truth.clear();
  out.clock_bias_at_step_m.clear();
  out.clock_drift_at_step_mps.clear();
  std::vector<double> t_true{s.gps_tow_s};
  std::vector<double> n_true{0.0};
  std::vector<double> e_true{0.0};
  for (const TruthStep& t : run.truth) {
    t_true.push_back(t.t_s);
    n_true.push_back(t.d_ne_m.x());
    e_true.push_back(t.d_ne_m.y());
  }
  std::vector<double> t_clock;
  for (const nav::StepEvent& e : run.steps) t_clock.push_back(e.t_s);
  std::uint64_t index = 0;
  for (const pdr::StepRecord& r : detected) {
    const double t = r.event.t_s;
    if (t <= run.truth.front().t_s - 0.5 / run.truth.front().frequency_hz || t > run.truth.back().t_s) continue;
    auto it = std::lower_bound(t_true.begin() + 1, t_true.end(), t);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(it - t_true.begin()), run.truth.size()) - 1;
    TruthStep ts = run.truth[k];
    ts.t_s = t;
    ts.d_ne_m = nav::Vec2(interpolate(t_true, n_true, t, [&] { return n_true.back(); }),
                          interpolate(t_true, e_true, t, [&] { return e_true.back(); }));
    // The walker's heading turns linearly over a turning step (imu_synthesis.hpp): the true
    // heading at a detection inside step k lies between psi_{k-1} and psi_k.
    if (k > 0) {
      const double frac = std::clamp((t - t_true[k]) / (t_true[k + 1] - t_true[k]), 0.0, 1.0);
      const double turn = std::remainder(run.truth[k].heading_rad - run.truth[k - 1].heading_rad, 2.0 * nav::kPi);
      ts.heading_rad = run.truth[k - 1].heading_rad + frac * turn;
    }
    nav::StepEvent ev = r.event;
    ev.index = ++index;
    out.steps.push_back(ev);
    out.truth.push_back(ts);
    const auto nearest_bias = [&] { return run.clock_bias_at_step_m[t < t_clock.front() ? 0 : t_clock.size() - 1]; };
    const auto nearest_drift = [&] {
      return run.clock_drift_at_step_mps[t < t_clock.front() ? 0 : t_clock.size() - 1];
    };
    out.clock_bias_at_step_m.push_back(interpolate(t_clock, run.clock_bias_at_step_m, t, nearest_bias));
    out.clock_drift_at_step_mps.push_back(interpolate(t_clock, run.clock_drift_at_step_mps, t, nearest_drift));
  }
  double length_error = 0.0;
  for (std::size_t i = 0; i < out.steps.size(); ++i) length_error += out.steps[i].length_m - out.truth[i].length_m;
  out.step_length_bias_m = out.steps.empty() ? 0.0 : length_error / static_cast<double>(out.steps.size());
  return out;
}

double calibrate_weinberg_k(const Scenario& s, const nav::LocalFrame& frame, int calibration_run, std::uint64_t seed) {
  const RunData run = generate_run(s, frame, calibration_run, seed);
  const std::vector<pdr::StepRecord> detected = detect(s, run, calibration_run, 1.0, 0.05);
  double model = 0.0;
  for (const pdr::StepRecord& r : detected) model += r.event.length_m;
  double truth = 0.0;
  for (const TruthStep& t : run.truth) truth += t.length_m;
  return model > 0.0 ? truth / model : 0.48;  // distance ratio: k scales every length
}

}  // namespace wns::sim

namespace wns::sim {

RawImuOptions calibrate_front_end(const Scenario& s, const nav::LocalFrame& frame, int calibration_run,
                                  std::uint64_t seed) {
  RawImuOptions o;
  o.weinberg_k = calibrate_weinberg_k(s, frame, calibration_run, seed);
  const RunData steps = with_front_end_steps(s, generate_run(s, frame, calibration_run, seed), calibration_run, o);
  std::vector<double> e;
  for (std::size_t i = 0; i < steps.steps.size(); ++i) {
    const double true_interval = 1.0 / steps.truth[i].frequency_hz;
    if (std::abs(steps.steps[i].duration_s - true_interval) > 0.25 * true_interval) continue;
    e.push_back(steps.steps[i].length_m / steps.truth[i].length_m - 1.0);
  }
  double mean_sq = 0.0;
  double diff_sq = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    mean_sq += e[i] * e[i];
    if (i > 0) diff_sq += (e[i] - e[i - 1]) * (e[i] - e[i - 1]);
  }
  if (e.size() >= 2) {
    mean_sq /= static_cast<double>(e.size());
    const double white2 = diff_sq / static_cast<double>(e.size() - 1) / 2.0;
    o.uncertainty.length_white_fraction = std::sqrt(white2);
    o.uncertainty.length_bias_fraction = std::sqrt(std::max(mean_sq - white2, 0.0));
  }
  o.uncertainty.gyro_noise_density_radps_rthz = s.errors.gyro_white_noise_dps_rthz * nav::kDegToRad;
  return o;
}

}  // namespace wns::sim

#include "wns/sim/generator.hpp"

#include "wns/nav/mechanization.hpp"
#include "wns/nav/range_model.hpp"
#include "wns/sim/random.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <map>

namespace wns::sim {

namespace {

using nav::kDegToRad;
using nav::Vec2;
using nav::Vec3;

double wrap_pi(double a) { return std::remainder(a, 2.0 * nav::kPi); }

/// True walk: step end times, headings, lengths and positions.
std::vector<TruthStep> true_walk(const Scenario& s) {
  std::vector<TruthStep> out;
  double t = s.gps_tow_s;
  Vec2 d = Vec2::Zero();
  std::size_t part = 0;
  int used_in_part = 0;
  for (std::size_t leg = 0; leg < s.legs.size(); ++leg) {
    // The gait's parts restart in every leg.
    part = 0;
    used_in_part = 0;
    for (int k = 0; k < s.legs[leg].steps; ++k) {
      if (used_in_part == s.gait[part].steps) {
        part = (part + 1) % s.gait.size();
        used_in_part = 0;
      }
      ++used_in_part;
      TruthStep st;
      st.frequency_hz = s.gait[part].frequency_hz;
      st.length_m = s.gait[part].length_m;
      st.heading_rad = s.legs[leg].heading_deg * kDegToRad;
      t += 1.0 / st.frequency_hz;
      st.t_s = t;
      d += st.length_m * Vec2(std::cos(st.heading_rad), std::sin(st.heading_rad));
      st.d_ne_m = d;
      st.leg = static_cast<int>(leg);
      out.push_back(st);
    }
  }
  return out;
}

/// True position at time t: uniform motion along each step's displacement.
Vec2 true_position(const std::vector<TruthStep>& walk, double t0_s, double t_s, std::size_t& hint) {
  while (hint < walk.size() && walk[hint].t_s < t_s) ++hint;
  if (hint >= walk.size()) return walk.back().d_ne_m;
  const double t_begin = hint == 0 ? t0_s : walk[hint - 1].t_s;
  const Vec2 d_begin = hint == 0 ? Vec2::Zero() : walk[hint - 1].d_ne_m;
  const double frac = (t_s - t_begin) / (walk[hint].t_s - t_begin);
  return d_begin + frac * (walk[hint].d_ne_m - d_begin);
}

/// True heading change carried by each step (the turn happens during a leg's first step).
double turn_of_step(const std::vector<TruthStep>& walk, std::size_t k) {
  if (k == 0) return 0.0;
  return wrap_pi(walk[k].heading_rad - walk[k - 1].heading_rad);
}

}  // namespace

SatelliteSky::SatelliteSky(const Scenario& s, const nav::LocalFrame& frame) : frame_(frame), t0_s_(s.gps_tow_s) {}

Vec3 SatelliteSky::position_ecef_m(const SatelliteSpec& sat, double t_s) const {
  const double dt = t_s - t0_s_;
  const double az = (sat.azimuth_deg + sat.azimuth_rate_dps * dt) * kDegToRad;
  const double el = (sat.elevation_deg + sat.elevation_rate_dps * dt) * kDegToRad;
  const Vec3 u = nav::direction_ecef(frame_.origin(), az, el);
  // |r0 + rho u| = R_orbit, rho > 0.
  const Vec3& r0 = frame_.origin_ecef_m();
  const double b = r0.dot(u);
  const double rho = -b + std::sqrt(b * b - r0.squaredNorm() + kGpsOrbitRadius_m * kGpsOrbitRadius_m);
  return r0 + rho * u;
}

double SatelliteSky::elevation_rad(const SatelliteSpec& sat, double t_s) const {
  return (sat.elevation_deg + sat.elevation_rate_dps * (t_s - t0_s_)) * kDegToRad;
}

namespace {

/// The detected steps' instants and the step-length model's lengths (each stage draws from its own stream).
struct DetectedSteps {
  std::vector<double> t_s;
  std::vector<double> length_m;
};

DetectedSteps detect_steps(const ErrorModel& e, const std::vector<TruthStep>& walk, double step_length_bias_m,
                           Rng& rng) {
  DetectedSteps d;
  d.t_s.resize(walk.size());
  d.length_m.resize(walk.size());
  for (std::size_t k = 0; k < walk.size(); ++k) {
    d.t_s[k] = walk[k].t_s + rng.normal(e.step_time_jitter_sigma_s);
    d.length_m[k] = walk[k].length_m + step_length_bias_m + rng.normal(e.step_length_white_sigma_m);
  }
  return d;
}

/// Mean true yaw rate times dt over (t_end - dt, t_end]: turn steps carry their heading change uniformly.
double true_turn_rad(const std::vector<TruthStep>& walk, double t0, double t_end, double dt, std::size_t& turn_step) {
  const double t_begin = t_end - dt;
  double angle = 0.0;
  while (turn_step < walk.size() && walk[turn_step].t_s <= t_begin) ++turn_step;
  for (std::size_t k = turn_step; k < walk.size(); ++k) {
    const double a = k == 0 ? t0 : walk[k - 1].t_s;
    const double b = walk[k].t_s;
    if (a >= t_end) break;
    const double turn = turn_of_step(walk, k);
    if (turn != 0.0) {
      const double overlap = std::min(b, t_end) - std::max(a, t_begin);
      if (overlap > 0.0) angle += turn * overlap / (b - a);
    }
  }
  return angle;
}

// Gyro at its sample rate: each sample is the mean true yaw rate over its
// interval plus the bias plus white noise of sigma = ARW sqrt(rate); the
// samples of each detected step interval make its heading increment.
void step_events(const ErrorModel& e, const std::vector<TruthStep>& walk, double t0, const DetectedSteps& d, Rng& rng,
                 RunData& out) {
  const double fs = e.gyro_rate_hz;
  const double dt_gyro = 1.0 / fs;
  const double sigma_gyro = e.gyro_white_noise_dps_rthz * kDegToRad * std::sqrt(fs);
  out.steps.resize(walk.size());
  std::size_t turn_step = 0;   // step whose true interval contains the sample
  std::size_t delivering = 0;  // step whose detected interval collects the sample
  double increment = 0.0;
  int samples_in_step = 0;
  auto finish_step = [&](std::size_t k) {
    nav::StepEvent& ev = out.steps[k];
    const double t_prev = k == 0 ? t0 : d.t_s[k - 1];
    ev.t_s = d.t_s[k];
    ev.index = k + 1;
    ev.frequency_hz = 1.0 / (d.t_s[k] - t_prev);
    ev.length_m = d.length_m[k];
    ev.heading_increment_rad = increment;
    ev.duration_s = samples_in_step * dt_gyro;
    ev.quality = 1.0;
    // The scenario's error model is the front end's stated one.
    ev.length_sigma_m = e.step_length_white_sigma_m;
    ev.length_bias_sigma_m = e.step_length_bias_sigma_m;
    ev.heading_increment_sigma_rad = e.gyro_white_noise_dps_rthz * kDegToRad * std::sqrt(ev.duration_s);
    increment = 0.0;
    samples_in_step = 0;
  };
  for (long j = 1; delivering < walk.size(); ++j) {
    const double t_end = t0 + static_cast<double>(j) * dt_gyro;
    const double angle = true_turn_rad(walk, t0, t_end, dt_gyro, turn_step);
    const double rate = angle / dt_gyro + out.gyro_bias_radps + rng.normal(sigma_gyro);
    while (delivering < walk.size() && t_end > d.t_s[delivering]) finish_step(delivering++);
    if (delivering >= walk.size()) break;
    increment += rate * dt_gyro;
    ++samples_in_step;
  }
}

// Receiver clock: a two-state random walk, sampled on the merged timeline of epochs and steps.
std::map<double, Eigen::Vector2d> receiver_clock(const ErrorModel& e, double t0, const std::vector<double>& t_epochs,
                                                 const std::vector<double>& t_steps, Rng& rng) {
  std::map<double, Eigen::Vector2d> clock_at;
  std::vector<double> times = t_epochs;
  times.insert(times.end(), t_steps.begin(), t_steps.end());
  std::sort(times.begin(), times.end());
  nav::ProcessNoise q;
  q.clock_bias_psd_m2_per_s = e.clock_bias_psd_m2_per_s;
  q.clock_drift_psd_m2_per_s3 = e.clock_drift_psd_m2_per_s3;
  Eigen::Vector2d x(rng.normal(e.clock_initial_bias_sigma_m), rng.normal(e.clock_initial_drift_sigma_mps));
  double t_prev = t0;
  for (double t : times) {
    const double dt = t - t_prev;
    if (dt > 0.0) {
      const Eigen::Matrix2d qd = nav::clock_process_noise(q, dt);
      const Eigen::LLT<Eigen::Matrix2d> llt(qd);
      const Eigen::Vector2d w = llt.matrixL() * Eigen::Vector2d(rng.normal(), rng.normal());
      x = Eigen::Vector2d(x(0) + x(1) * dt, x(1)) + (llt.info() == Eigen::Success ? w : Eigen::Vector2d::Zero());
      t_prev = t;
    }
    clock_at[t] = x;
  }
  // Draws for t == t0 (the first epoch) leave the initial state as it is.
  return clock_at;
}

/// One satellite at t seen from r_user, its pseudorange the geometric range (Sagnac included) from its position at
/// transmission time (time of flight iterated); the caller adds the errors.
nav::SatelliteMeasurement measurement(const SatelliteSky& sky, const SatelliteSpec& spec, double t,
                                      const Vec3& r_user) {
  double tau = 0.075;
  Vec3 r_sat = sky.position_ecef_m(spec, t - tau);
  nav::RangeGeometry g;
  for (int it = 0; it < 3; ++it) {
    g = nav::range_geometry(r_sat, r_user);
    tau = g.range_m / nav::kSpeedOfLight_mps;
    r_sat = sky.position_ecef_m(spec, t - tau);
  }
  g = nav::range_geometry(r_sat, r_user);
  nav::SatelliteMeasurement meas;
  meas.prn = spec.prn;
  meas.system = 'G';
  meas.r_sat_ecef_m = r_sat;
  meas.elevation_rad = sky.elevation_rad(spec, t);
  meas.pseudorange_m = g.range_m;
  return meas;
}

/// A satellite's carrier at the last epoch, for the next epoch's time difference.
struct CarrierKept {
  double carrier_m = 0.0;  ///< true range, receiver clock and troposphere, with the epoch's noise
  Vec3 r_sat_ecef_m = Vec3::Zero();
};

/// The time difference of the carrier against the last epoch (the ambiguity gone); updates `kept`.
void add_phase_difference(const nav::SatelliteMeasurement& meas, double carrier_m, double sigma_m, Rng& rng,
                          std::map<int, CarrierKept>& kept, std::map<int, CarrierKept>& now, nav::GnssEpoch& epoch) {
  const double sin_el = std::max(std::sin(meas.elevation_rad), 0.1);
  const double noisy = carrier_m + rng.normal(sigma_m * std::sqrt(1.0 + 1.0 / (sin_el * sin_el)));
  now[meas.prn] = CarrierKept{noisy, meas.r_sat_ecef_m};
  const auto before = kept.find(meas.prn);
  if (before == kept.end()) return;
  nav::PhaseDifference d;
  d.prn = meas.prn;
  d.system = meas.system;
  d.delta_m = noisy - before->second.carrier_m;
  d.r_sat_ecef_m = meas.r_sat_ecef_m;
  d.r_sat_before_ecef_m = before->second.r_sat_ecef_m;
  d.elevation_rad = meas.elevation_rad;
  epoch.phase.satellites.push_back(d);
}

/// The GNSS epochs: per-satellite multipath (first-order Gauss-Markov, steady-state sigma), white noise, the
/// troposphere residual and the receiver clock on the true range of each satellite the epoch's leg sees, and with
/// errors.carrier_phase_sigma_m each satellite's carrier differenced against the last epoch.
void gnss_epochs(const Scenario& s, const nav::LocalFrame& frame, const std::vector<double>& t_epochs,
                 const std::map<double, Eigen::Vector2d>& clock_at, Rng& mp_rng, Rng& pr_rng, Rng& phase_rng,
                 RunData& out) {
  std::map<int, CarrierKept> carrier_kept;
  double t_before = 0.0;
  const ErrorModel& e = s.errors;
  const std::vector<TruthStep>& walk = out.truth;
  const double t0 = s.gps_tow_s;
  std::vector<double> multipath(s.satellites.size());
  for (double& m : multipath) m = mp_rng.normal(e.multipath_sigma_m);
  const SatelliteSky sky(s, frame);
  // Leg in force at each epoch: from the first epoch at or after the leg's first step.
  std::vector<double> leg_first_step_t;
  std::size_t first = 0;
  for (const Leg& leg : s.legs) {
    leg_first_step_t.push_back(walk[first].t_s);
    first += static_cast<std::size_t>(leg.steps);
  }
  std::size_t hint = 0;
  double t_prev_epoch = t0;
  for (double t : t_epochs) {
    const double a = std::exp(-(t - t_prev_epoch) / e.multipath_correlation_s);
    for (double& m : multipath) m = a * m + std::sqrt(1.0 - a * a) * mp_rng.normal(e.multipath_sigma_m);
    t_prev_epoch = t;
    std::size_t leg = 0;
    while (leg + 1 < s.legs.size() && leg_first_step_t[leg + 1] <= t) ++leg;
    const Vec2 d_true = true_position(walk, t0, t, hint);
    const Vec3 r_user = frame.ecef_from_moved(d_true);
    const double cb = clock_at.at(t)(0);
    nav::GnssEpoch epoch;
    epoch.t_s = t;
    epoch.phase.t_before_s = t_before;
    std::map<int, CarrierKept> carrier_now;
    for (std::size_t i = 0; i < s.satellites.size(); ++i) {
      const SatelliteSpec& spec = s.satellites[i];
      const double white = pr_rng.normal(e.pseudorange_white_sigma_m);
      const auto& vis = s.legs[leg].visible;
      if (std::find(vis.begin(), vis.end(), spec.prn) == vis.end()) continue;
      nav::SatelliteMeasurement meas = measurement(sky, spec, t, r_user);
      const double carrier = meas.pseudorange_m + cb + out.troposphere_zenith_m / std::sin(meas.elevation_rad);
      meas.pseudorange_m = carrier + multipath[i] + white;
      if (e.carrier_phase_sigma_m > 0.0) {
        add_phase_difference(meas, carrier, e.carrier_phase_sigma_m, phase_rng, carrier_kept, carrier_now, epoch);
      }
      epoch.satellites.push_back(meas);
    }
    carrier_kept.swap(carrier_now);
    t_before = t;
    out.epochs.push_back(epoch);
    out.epoch_truth_d_ne_m.push_back(d_true);
  }
}

}  // namespace

RunData generate_run(const Scenario& s, const nav::LocalFrame& frame, int run, std::uint64_t seed) {
  const ErrorModel& e = s.errors;
  RunData out;
  out.truth = true_walk(s);
  const std::vector<TruthStep>& walk = out.truth;
  const double t0 = s.gps_tow_s;
  const auto run_id = static_cast<std::uint64_t>(run);

  Rng biases(seed, run_id, Stream::kBiases);
  out.gyro_bias_radps = biases.normal(e.gyro_bias_sigma_dps * kDegToRad);
  out.step_length_bias_m = biases.normal(e.step_length_bias_sigma_m);
  out.troposphere_zenith_m = biases.normal(e.troposphere_residual_zenith_m);
  out.true_start_heading_rad = walk.front().heading_rad;
  out.start_heading_rad = out.true_start_heading_rad + e.initial_heading_error_deg * kDegToRad;

  Rng step_rng(seed, run_id, Stream::kSteps);
  const DetectedSteps detected = detect_steps(e, walk, out.step_length_bias_m, step_rng);
  Rng gyro_rng(seed, run_id, Stream::kGyro);
  step_events(e, walk, t0, detected, gyro_rng, out);

  // GNSS epochs at multiples of the interval after the start, up to the last step.
  std::vector<double> t_epochs;
  for (long m = 0;; ++m) {
    const double t = t0 + static_cast<double>(m) * s.epoch_interval_s;
    if (t > detected.t_s.back()) break;
    t_epochs.push_back(t);
  }
  Rng clock_rng(seed, run_id, Stream::kClock);
  const std::map<double, Eigen::Vector2d> clock_at = receiver_clock(e, t0, t_epochs, detected.t_s, clock_rng);
  for (double t : detected.t_s) {
    out.clock_bias_at_step_m.push_back(clock_at.at(t)(0));
    out.clock_drift_at_step_mps.push_back(clock_at.at(t)(1));
  }
  Rng mp_rng(seed, run_id, Stream::kMultipath);
  Rng pr_rng(seed, run_id, Stream::kPseudorange);
  Rng phase_rng(seed, run_id, Stream::kPhase);
  gnss_epochs(s, frame, t_epochs, clock_at, mp_rng, pr_rng, phase_rng, out);
  return out;
}

}  // namespace wns::sim

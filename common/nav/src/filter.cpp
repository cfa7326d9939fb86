#include "wns/nav/filter.hpp"

#include "wns/nav/chi2.hpp"
#include "wns/nav/measurement_model.hpp"

#include "covariance_kernels.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace wns::nav {

std::vector<std::string> validate(const FilterOptions& o) {
  std::vector<std::string> errors;
  auto positive = [&errors](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) errors.push_back(std::string(name) + " must be a finite positive number");
  };
  auto non_negative = [&errors](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) errors.push_back(std::string(name) + " must be a finite number >= 0");
  };
  positive(o.init_position_sigma_m, "init_position_sigma_m");
  positive(o.init_velocity_sigma_mps, "init_velocity_sigma_mps");
  positive(o.init_heading_sigma_rad, "init_heading_sigma_rad");
  positive(o.init_step_length_sigma_m, "init_step_length_sigma_m");
  positive(o.init_gyro_bias_sigma_radps, "init_gyro_bias_sigma_radps");
  positive(o.init_clock_bias_sigma_m, "init_clock_bias_sigma_m");
  positive(o.init_clock_drift_sigma_mps, "init_clock_drift_sigma_mps");
  non_negative(o.noise.heading_psd_rad2_per_s, "noise.heading_psd_rad2_per_s");
  non_negative(o.noise.gyro_bias_psd_rad2_per_s3, "noise.gyro_bias_psd_rad2_per_s3");
  non_negative(o.noise.step_length_white_sigma_m, "noise.step_length_white_sigma_m");
  non_negative(o.noise.step_length_bias_psd_m2_per_s, "noise.step_length_bias_psd_m2_per_s");
  non_negative(o.noise.step_time_sigma_s, "noise.step_time_sigma_s");
  non_negative(o.noise.clock_bias_psd_m2_per_s, "noise.clock_bias_psd_m2_per_s");
  non_negative(o.noise.clock_drift_psd_m2_per_s3, "noise.clock_drift_psd_m2_per_s3");
  positive(o.pseudorange_sigma_m, "pseudorange_sigma_m");
  positive(o.pseudorange_rate_sigma_mps, "pseudorange_rate_sigma_mps");
  positive(o.standing_after_s, "standing_after_s");
  positive(o.multipath_sigma_m, "multipath_sigma_m");
  positive(o.multipath_correlation_s, "multipath_correlation_s");
  non_negative(o.noise.step_length_bias_sigma_m, "noise.step_length_bias_sigma_m");
  if (!(o.noise.step_length_correlation_s > 0.0)) errors.push_back("noise.step_length_correlation_s must be > 0");
  non_negative(o.pseudorange_floor_sigma_m, "pseudorange_floor_sigma_m");
  non_negative(o.cn0_noise_m2_hz, "cn0_noise_m2_hz");
  positive(o.init_inter_system_bias_sigma_m, "init_inter_system_bias_sigma_m");
  non_negative(o.inter_system_bias_psd_m2_per_s, "inter_system_bias_psd_m2_per_s");
  positive(o.troposphere_zenith_sigma_m, "troposphere_zenith_sigma_m");
  positive(o.robust_k0, "robust_k0");
  positive(o.phase_sigma_a_m, "phase_sigma_a_m");
  non_negative(o.phase_sigma_b_m, "phase_sigma_b_m");
  non_negative(o.phase_delay_rate_sigma_mps, "phase_delay_rate_sigma_mps");
  non_negative(o.phase_motion_horizontal_sigma_m, "phase_motion_horizontal_sigma_m");
  non_negative(o.phase_motion_vertical_sigma_m, "phase_motion_vertical_sigma_m");
  std::vector<std::pair<char, double>> factors;
  std::string factor_error;
  if (!parse_system_factors(o.system_sigma_factors, factors, factor_error)) errors.push_back(factor_error);
  if (!(o.gate_alpha > 0.0 && o.gate_alpha < 1.0)) {
    errors.push_back("gate_alpha must lie in (0, 1)");
  } else if (o.robust_weighting && !(o.robust_k0 * o.robust_k0 < chi2_1dof_threshold(o.gate_alpha))) {
    errors.push_back("robust_k0 must be below the gate's sqrt(chi2_1(1 - gate_alpha))");
  }
  if (!(o.protection_level_risk > 0.0 && o.protection_level_risk < 1.0)) {
    errors.push_back("protection_level_risk must lie in (0, 1)");
  }
  return errors;
}

bool parse_system_factors(const std::string& text, std::vector<std::pair<char, double>>& out, std::string& error) {
  out.clear();
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find(',', begin);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(begin, end - begin);
    char* rest = nullptr;
    const double v = item.size() > 2 ? std::strtod(item.c_str() + 2, &rest) : 0.0;
    if (item.size() < 3 || item[1] != ':' || rest != item.c_str() + item.size() || !(v > 0.0) || !std::isfinite(v)) {
      error = "system_sigma_factors: '" + item + "' is not SYSTEM:FACTOR with a factor > 0";
      return false;
    }
    out.emplace_back(item[0], v);
    begin = end + 1;
  }
  return true;
}

int multipath_key(char system, int prn) { return system * 1000 + prn; }
int inter_system_bias_key(char system) { return system * 1000; }

double protection_level_m(const Mat2& c, double risk) {
  // Larger eigenvalue of the symmetric 2x2: (a + d) / 2 + sqrt(((a - d) / 2)^2 + b^2).
  const double half_sum = 0.5 * (c(0, 0) + c(1, 1));
  const double half_diff = 0.5 * (c(0, 0) - c(1, 1));
  const double major = half_sum + std::sqrt(half_diff * half_diff + c(0, 1) * c(0, 1));
  return std::sqrt(-2.0 * std::log(risk) * std::max(major, 0.0));
}

WnsGpsFilter::WnsGpsFilter(const FilterOptions& options, const LocalFrame& frame, const FilterStart& start)
    : options_(options), frame_(frame), pseudorange_gate_(chi2_1dof_threshold(options.gate_alpha)) {
  std::string unused;
  parse_system_factors(options.system_sigma_factors, system_factor_, unused);
  nominal_.t_s = start.t_s;
  last_epoch_t_s_ = start.t_s;
  nominal_.d_ne_m = start.d_ne_m;
  nominal_.heading_rad = start.heading_rad;
  nominal_.clock_bias_m = start.clock_bias_m;
  nominal_.clock_drift_mps = start.clock_drift_mps;
  Vec9 sigma;
  sigma << options.init_position_sigma_m, options.init_position_sigma_m, options.init_velocity_sigma_mps,
      options.init_velocity_sigma_mps, options.init_heading_sigma_rad, options.init_step_length_sigma_m,
      options.init_gyro_bias_sigma_radps, options.init_clock_bias_sigma_m, options.init_clock_drift_sigma_mps;
  p_ = sigma.cwiseAbs2().asDiagonal();
}

std::vector<std::string> validate(const FilterSnapshot& s) {
  std::vector<std::string> errors;
  const auto k = static_cast<Eigen::Index>(s.multipath_keys.size());
  if (s.multipath_m.size() != k || s.multipath_cross.rows() != (k > 0 ? kStateSize : 0) ||
      s.multipath_cross.cols() != k || s.multipath_cov.rows() != k || s.multipath_cov.cols() != k) {
    errors.push_back("multipath state sizes disagree with the " + std::to_string(k) + " satellite keys");
  }
  const WnsNominal& x = s.nominal;
  for (double v : {s.origin.lat_rad, s.origin.lon_rad, s.origin.height_m, x.t_s, x.d_ne_m.x(), x.d_ne_m.y(),
                   x.v_ne_mps.x(), x.v_ne_mps.y(), x.heading_rad, x.step_length_correction_m, x.gyro_bias_radps,
                   x.clock_bias_m, x.clock_drift_mps, x.step_length_m, x.step_frequency_hz, x.step_duration_s}) {
    if (!std::isfinite(v)) {
      errors.push_back("a non-finite nominal state or origin");
      break;
    }
  }
  if (std::isinf(s.clone_t_s) || std::isinf(s.pending_clone_t_s) || !std::isfinite(s.pending_clone_lever_s)) {
    errors.push_back("an infinite clone time or a non-finite clone lever");
  }
  if (!s.covariance.allFinite() || !s.multipath_m.allFinite() || !s.multipath_cross.allFinite() ||
      !s.multipath_cov.allFinite()) {
    errors.push_back("a non-finite covariance or multipath state");
  } else if ((s.covariance - s.covariance.transpose()).cwiseAbs().maxCoeff() >
                 1e-9 * std::max(1.0, s.covariance.cwiseAbs().maxCoeff()) ||
             (s.covariance.diagonal().array() < 0.0).any()) {
    errors.push_back("a covariance that is not symmetric with a non-negative diagonal");
  }
  return errors;
}

WnsGpsFilter::WnsGpsFilter(const FilterOptions& options, const FilterSnapshot& snapshot)
    : options_(options),
      frame_(snapshot.origin),
      nominal_(snapshot.nominal),
      p_(snapshot.covariance),
      pseudorange_gate_(chi2_1dof_threshold(options.gate_alpha)),
      mp_key_(snapshot.multipath_keys),
      mp_m_(snapshot.multipath_m),
      p_bm_(snapshot.multipath_cross),
      p_mm_(snapshot.multipath_cov),
      clone_t_s_(snapshot.clone_t_s),
      pending_clone_t_s_(snapshot.pending_clone_t_s),
      pending_clone_lever_s_(snapshot.pending_clone_lever_s),
      last_epoch_t_s_(snapshot.nominal.t_s) {
  // Multipath priors follow the elevation at every epoch; until the next, the zenith value.
  mp_prior_var_.assign(mp_key_.size(), options.multipath_sigma_m * options.multipath_sigma_m);
  for (std::size_t i = 0; i < mp_key_.size(); ++i) {
    if (mp_key_[i] == kTroposphereKey) mp_prior_var_[i] = std::pow(options.troposphere_zenith_sigma_m, 2);
    else if (mp_key_[i] == kCloneNorthKey || mp_key_[i] == kCloneEastKey) mp_prior_var_[i] = 0.0;
    else if (mp_key_[i] % 1000 == 0) mp_prior_var_[i] = std::pow(options.init_inter_system_bias_sigma_m, 2);
  }
  std::string unused;
  parse_system_factors(options.system_sigma_factors, system_factor_, unused);
}

FilterSnapshot WnsGpsFilter::snapshot() const {
  FilterSnapshot s;
  s.origin = frame_.origin();
  s.nominal = nominal_;
  s.covariance = p_;
  s.multipath_keys = mp_key_;
  s.multipath_m = mp_m_;
  s.multipath_cross = p_bm_;
  s.multipath_cov = p_mm_;
  s.clone_t_s = clone_t_s_;
  s.pending_clone_t_s = pending_clone_t_s_;
  s.pending_clone_lever_s = pending_clone_lever_s_;
  return s;
}

StepReport WnsGpsFilter::on_step(const StepEvent& step) {
  StepReport report;
  if (!(step.t_s > nominal_.t_s) || !(step.frequency_hz > 0.0) || !(step.duration_s > 0.0) ||
      !std::isfinite(step.length_m) || !std::isfinite(step.heading_increment_rad)) {
    report.warnings.push_back("step " + std::to_string(step.index) +
                              " rejected: time not after the last step, or a non-finite or non-positive field");
    return report;
  }
  const WnsNominal before = nominal_;
  SmootherNode filtered;
  if (smoother_store_) filtered = node();
  const std::vector<AugmentedReset> resets = reset_clone();
  nominal_ = mechanize_step(nominal_, step);
  const StepMotion motion = step_motion(before, nominal_);
  const ProcessNoise noise = step_noise(step);
  Mat9 phi;
  Mat9 qd;
  if (options_.discretization == Discretization::kPaperContinuous) {
    paper_discrete_transition(motion, noise, phi, qd);
  } else {
    exact_step_transition(motion, noise, phi, qd);
  }
  // (16) discretized: P_k = Phi P Phi^T + Qd.
  p_ = phi * p_ * phi.transpose() + qd;
  p_ = (0.5 * (p_ + p_.transpose())).eval();
  const Eigen::VectorXd a = propagate_augmented(phi, motion.dt_s);
  if (smoother_store_) {
    const std::string error = smoother_store_->push(transition_record(filtered, phi, a, node(), resets));
    if (!error.empty()) report.warnings.push_back("step " + std::to_string(step.index) + ": " + error);
  }

  // Epochs held for this step: those at or before its time.
  std::vector<GnssEpoch> still_held;
  for (const GnssEpoch& e : held_) {
    if (e.t_s <= nominal_.t_s) {
      report.updates.push_back(apply_epoch(e));
    } else {
      still_held.push_back(e);
    }
  }
  held_.swap(still_held);
  return report;
}

ProcessNoise WnsGpsFilter::step_noise(const StepEvent& step) const {
  ProcessNoise q = options_.noise;
  if (!options_.use_step_sigmas) return q;
  // The front end's stated sigmas for this step replace the configured ones.
  if (step.length_sigma_m > 0.0) q.step_length_white_sigma_m = step.length_sigma_m;
  if (step.length_bias_sigma_m > 0.0) q.step_length_bias_sigma_m = step.length_bias_sigma_m;
  // sigma_psi^2 = psd T over the step's duration T.
  if (step.heading_increment_sigma_rad > 0.0) {
    q.heading_psd_rad2_per_s = step.heading_increment_sigma_rad * step.heading_increment_sigma_rad / step.duration_s;
  }
  return q;
}

Eigen::VectorXd WnsGpsFilter::propagate_augmented(const Mat9& phi, double dt_s) {
  const Eigen::Index k = mp_m_.size();
  if (k == 0) return Eigen::VectorXd();
  // x_k = a x_{k-1} + w per state:
  //   multipath:           a = exp(-dt / tau), var(w) = sigma^2 (1 - a^2);
  //   inter-system bias:   a = 1, var(w) = psd dt (random walk);
  //   troposphere:         a = 1, var(w) = 0 (random constant);
  //   clone of D:          a = 1, var(w) = 0 (the moved distance at an epoch gone by).
  Eigen::VectorXd a = Eigen::VectorXd::Ones(k);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(k);
  const double a_mp = std::exp(-dt_s / options_.multipath_correlation_s);
  for (Eigen::Index i = 0; i < k; ++i) {
    const int key = mp_key_[static_cast<std::size_t>(i)];
    if (key == kTroposphereKey || key == kCloneNorthKey || key == kCloneEastKey) continue;
    if (key % 1000 == 0) {
      q(i) = options_.inter_system_bias_psd_m2_per_s * dt_s;
      continue;
    }
    a(i) = a_mp;
    q(i) = mp_prior_var_[static_cast<std::size_t>(i)] * (1.0 - a_mp * a_mp);
  }
  mp_m_ = mp_m_.cwiseProduct(a);
  p_bm_ = phi * p_bm_ * a.asDiagonal();
  p_mm_ = a.asDiagonal() * p_mm_ * a.asDiagonal();
  p_mm_.diagonal() += q;
  return a;
}

namespace {

/// The measurement counts of `from` added to `to`.
void add_counts(UpdateReport& to, const UpdateReport& from) {
  to.used += from.used;
  to.rejected += from.rejected;
  to.downweighted += from.downweighted;
  to.phase_used += from.phase_used;
  to.phase_rejected += from.phase_rejected;
  to.phase_skipped += from.phase_skipped;
  to.rejected_prns.insert(to.rejected_prns.end(), from.rejected_prns.begin(), from.rejected_prns.end());
  if (from.clock_jump) {
    to.clock_jump = true;
    to.clock_jump_m = from.clock_jump_m;
  }
}

}  // namespace

UpdateReport WnsGpsFilter::on_epoch(const GnssEpoch& epoch) {
  if (options_.epoch_timing == EpochTiming::kInterpolateNextStep && epoch.t_s > nominal_.t_s &&
      epoch.t_s - nominal_.t_s <= options_.standing_after_s) {
    held_.push_back(epoch);
    UpdateReport held;
    held.t_s = epoch.t_s;
    held.held = true;
    return held;
  }
  // Epochs held longer than the standing time are applied now, the walker standing still.
  std::vector<GnssEpoch> stale;
  stale.swap(held_);
  UpdateReport report;
  for (const GnssEpoch& e : stale) add_counts(report, apply_epoch(e));
  if (!stale.empty()) {
    report.warnings.push_back(std::to_string(stale.size()) + " held epochs applied without a step (standing)");
  }
  const UpdateReport now = apply_epoch(epoch);
  report.t_s = now.t_s;
  add_counts(report, now);
  report.nis = now.nis;
  report.nis_dof = now.nis_dof;
  report.warnings.insert(report.warnings.end(), now.warnings.begin(), now.warnings.end());
  return report;
}

double WnsGpsFilter::lever_s(double t_s) const {
  const double dt = t_s - nominal_.t_s;
  // The walker moves with the last step's velocity while steps keep coming.
  return (dt <= options_.standing_after_s && nominal_.step_duration_s > 0.0) ? dt : 0.0;
}

namespace {

/// IGG-III variance factor for a standardized innovation k0 < v <= k1: (v / k0) ((k1 - k0) / (k1 - v))^2.
double igg3_inflation(double v, double k0, double k1) { return (v / k0) * std::pow((k1 - k0) / (k1 - v), 2); }

}  // namespace

UpdateReport WnsGpsFilter::apply_epoch(const GnssEpoch& epoch) {
  UpdateReport report;
  report.t_s = epoch.t_s;
  const double dt_clock = epoch.t_s - nominal_.t_s;
  const double dt_move = lever_s(epoch.t_s);
  if (dt_clock < -nominal_.step_duration_s - 1e-9) {
    report.warnings.push_back("epoch older than the last step interval: ignored");
    return report;
  }
  EpochPoint point = epoch_point(frame_, nominal_, dt_move, dt_clock);
  const Eigen::Matrix2d q_clock = clock_process_noise(options_.noise, std::abs(dt_clock));
  const Geodetic g_user = frame_.geodetic_from_moved(point.d_ne_m);
  const Vec3 down = down_unit_ecef(g_user.lat_rad, g_user.lon_rad);
  const int n_rows_max = static_cast<int>(epoch.satellites.size()) * (options_.use_doppler ? 2 : 1);
  if (n_rows_max > kMaxSatellites) report.warnings.push_back("epoch with more than 32 measurements: the first used");
  MatH h(std::min(n_rows_max, static_cast<int>(kMaxSatellites)), kStateSize);
  VecZ z(h.rows());
  VecZ r(h.rows());
  int n = 0;
  std::vector<AugmentedRow> aug;
  const double k1 = std::sqrt(pseudorange_gate_);
  // Per-measurement gate against the prior: v^2 = z^2 / (H P H^T + R) <= chi2_1(1 - alpha);
  // with robust weighting R is inflated for k0 < v <= k1 (IGG-III, see FilterOptions).
  const auto gate_and_add = [&](const LinearizedMeasurement& m, double measured, double variance,
                                const AugmentedRow& ar, bool robust) {
    double s_prior = 0.0;
    const double zi = prior_innovation(m, measured, ar, s_prior);
    const double v = std::abs(zi) / std::sqrt(s_prior + variance);
    if (v > k1) return false;
    if (robust && v > options_.robust_k0) {
      variance *= igg3_inflation(v, options_.robust_k0, k1);
      ++report.downweighted;
    }
    h.row(n) = m.h;
    z(n) = zi;
    r(n) = variance;
    aug.push_back(ar);
    ++n;
    return true;
  };
  rows_.clear();
  for (const SatelliteMeasurement& sat : epoch.satellites) {
    if (!std::isfinite(sat.pseudorange_m) || !sat.r_sat_ecef_m.allFinite()) {
      report.warnings.push_back("satellite " + std::to_string(sat.prn) + ": non-finite measurement ignored");
      continue;
    }
    PseudorangeRow row;
    row.sat = &sat;
    row.pr = pseudorange_measurement(point, sat);
    row.elevation_rad = elevation_rad(sat, row.pr, down);
    row.variance_m2 = pseudorange_variance(sat, row.elevation_rad) + q_clock(0, 0);
    row.ar = pseudorange_augmentation(sat, row.elevation_rad);
    rows_.push_back(row);
  }
  absorb_clock_jump(epoch.t_s, rows_, point, report);
  for (const PseudorangeRow& row : rows_) {
    if (n >= h.rows()) break;
    const SatelliteMeasurement& sat = *row.sat;
    if (!gate_and_add(row.pr, sat.pseudorange_m, row.variance_m2, row.ar, options_.robust_weighting)) {
      ++report.rejected;
      report.rejected_prns.push_back(sat.prn);
      continue;
    }
    if (options_.use_doppler && sat.has_doppler && n < h.rows()) {
      const double var = options_.pseudorange_rate_sigma_mps * options_.pseudorange_rate_sigma_mps + q_clock(1, 1);
      if (!gate_and_add(pseudorange_rate_measurement(point, nominal_, sat), sat.pseudorange_rate_mps, var,
                        AugmentedRow{}, false)) {
        ++report.rejected;
      }
    }
  }
  h.conservativeResize(n, kStateSize);
  z.conservativeResize(n);
  r.conservativeResize(n);
  if (n > 0) joseph_update_augmented(h, aug, z, r, report);
  apply_phase_differences(epoch, dt_move, dt_clock, report);
  last_epoch_t_s_ = epoch.t_s;
  last_epoch_stepped_ = report.clock_jump;
  return report;
}

double WnsGpsFilter::prior_innovation(const LinearizedMeasurement& m, double measured, const AugmentedRow& ar,
                                      double& s_prior) const {
  double z = m.predicted - measured;  // (29) z = rho_WNS - rho_GPS
  s_prior = m.h * p_ * m.h.transpose();
  for (int j = 0; j < ar.n; ++j) {
    z += ar.coef[j] * mp_m_(ar.col[j]);
    s_prior += 2.0 * ar.coef[j] * m.h.dot(p_bm_.col(ar.col[j]));
    for (int l = 0; l < ar.n; ++l) s_prior += ar.coef[j] * ar.coef[l] * p_mm_(ar.col[j], ar.col[l]);
  }
  return z;
}

double WnsGpsFilter::elevation_rad(const SatelliteMeasurement& sat, const LinearizedMeasurement& pr, const Vec3& down) {
  return sat.elevation_rad >= 0.0 ? sat.elevation_rad : std::asin(pr.geometry.los_sat_to_user.dot(down));
}

double WnsGpsFilter::pseudorange_variance(const SatelliteMeasurement& sat, double el) const {
  // sigma^2 = F_sys^2 [ sigma_el^2 + floor^2 + c_cn0 10^(-C/N0 / 10) ]  (FilterOptions)
  double sigma_el = options_.pseudorange_sigma_m;
  if (options_.elevation_weighting) sigma_el /= std::max(std::sin(el), 0.1);
  double var = sigma_el * sigma_el + options_.pseudorange_floor_sigma_m * options_.pseudorange_floor_sigma_m;
  if (sat.cn0_dbhz > 0.0) var += options_.cn0_noise_m2_hz * std::pow(10.0, -sat.cn0_dbhz / 10.0);
  for (const auto& [system, factor] : system_factor_) {
    if (system == sat.system) var *= factor * factor;
  }
  return var;
}

WnsGpsFilter::AugmentedRow WnsGpsFilter::pseudorange_augmentation(const SatelliteMeasurement& sat, double el) {
  AugmentedRow ar;
  const double mapping = 1.0 / std::max(std::sin(el), 0.1);
  if (options_.multipath_states) {
    const double sigma = options_.multipath_sigma_m * (options_.multipath_elevation_scaling ? mapping : 1.0);
    ar.col[ar.n] = augmented_index(multipath_key(sat.system, sat.prn), sigma);
    mp_prior_var_[static_cast<std::size_t>(ar.col[ar.n])] = sigma * sigma;  // follows the elevation
    ar.coef[ar.n++] = 1.0;
  }
  if (options_.inter_system_bias_states && sat.system != options_.clock_reference_system) {
    // rho = range + c_bias + isb_sys - sat_clock + delays
    ar.col[ar.n] = augmented_index(inter_system_bias_key(sat.system), options_.init_inter_system_bias_sigma_m);
    ar.coef[ar.n++] = 1.0;
  }
  if (options_.troposphere_state) {
    // rho = ... + T_z / max(sin el, 0.1)
    ar.col[ar.n] = augmented_index(kTroposphereKey, options_.troposphere_zenith_sigma_m);
    ar.coef[ar.n++] = mapping;
  }
  return ar;
}

int WnsGpsFilter::augmented_index(int key, double prior_sigma) {
  for (std::size_t i = 0; i < mp_key_.size(); ++i) {
    if (mp_key_[i] == key) return static_cast<int>(i);
  }
  const auto k = static_cast<Eigen::Index>(mp_key_.size());
  mp_key_.push_back(key);
  mp_prior_var_.push_back(prior_sigma * prior_sigma);
  mp_m_.conservativeResize(k + 1);
  mp_m_(k) = 0.0;
  p_bm_.conservativeResize(kStateSize, k + 1);
  p_bm_.col(k).setZero();
  p_mm_.conservativeResize(k + 1, k + 1);
  p_mm_.row(k).setZero();
  p_mm_.col(k).setZero();
  p_mm_(k, k) = prior_sigma * prior_sigma;
  return static_cast<int>(k);
}

void WnsGpsFilter::joseph_update_augmented(const MatH& h, const std::vector<AugmentedRow>& aug, const VecZ& z,
                                           const VecZ& r_diag, UpdateReport& report) {
  if (mp_m_.size() == 0) {
    joseph_update(h, z, r_diag, report);
    return;
  }
  const Eigen::Index nb = kStateSize;
  const Eigen::Index nm = mp_m_.size();
  const Eigen::Index m = h.rows();
  Eigen::MatrixXd hf = Eigen::MatrixXd::Zero(m, nb + nm);
  hf.leftCols(nb) = h;
  for (Eigen::Index i = 0; i < m; ++i) {
    const AugmentedRow& ar = aug[static_cast<std::size_t>(i)];
    for (int j = 0; j < ar.n; ++j) hf(i, nb + ar.col[j]) = ar.coef[j];
  }
  double nis = 0.0;
  Eigen::MatrixXd p = full_covariance();
  Eigen::MatrixXd pht = covariance_times_transpose(p, hf);
  Eigen::MatrixXd s = hf.lazyProduct(pht);
  s.diagonal() += r_diag;
  if (!dense_update(p, pht, s, z, nis)) {
    report.warnings.push_back("innovation covariance not positive definite: update skipped");
    return;
  }
  report.used += static_cast<int>(m);
  report.nis = nis;
  report.nis_dof = static_cast<int>(m);
}

bool WnsGpsFilter::dense_update(Eigen::MatrixXd& p, Eigen::MatrixXd& pht, const Eigen::MatrixXd& s,
                                const Eigen::VectorXd& z, double& nis) {
  const Eigen::Index nb = kStateSize;
  const Eigen::Index nm = mp_m_.size();
  const Eigen::Index n = p.rows();
  const Eigen::LLT<Eigen::MatrixXd> llt(s);
  if (llt.info() != Eigen::Success) return false;
  // With S = L L^T and W = L^-1 (H P): K = W^T L^-1, dx = W^T (L^-1 z), and the Joseph form with this K,
  // P - K (H P) - (H P)^T K^T + K S K^T, is P - W^T W: one rank-m update of the lower triangle, mirrored.
  // W^T = (P H^T) L^-T, in place of P H^T.
  solve_lower_transposed_right(llt.matrixLLT(), pht);
  const Eigen::VectorXd wz = llt.matrixL().solve(z);
  const Eigen::VectorXd dx = pht * wz;
  subtract_lower_product(p.data(), n, pht.data(), pht.outerStride(), pht.data(), pht.outerStride(), pht.cols());
  mirror_lower(p);
  p_ = p.topLeftCorner(nb, nb);
  p_bm_ = p.topRightCorner(nb, nm);
  p_mm_ = p.bottomRightCorner(nm, nm);
  nis = wz.squaredNorm();
  correct(dx.head<kStateSize>());
  mp_m_ -= dx.tail(nm);
  return true;
}

UpdateReport WnsGpsFilter::on_position_fix(double t_s, const Vec2& d_ne_m, const Mat2& covariance_m2,
                                           double gate_alpha) {
  UpdateReport report;
  report.t_s = t_s;
  const double dt_move = lever_s(t_s);
  MatH h = MatH::Zero(2, kStateSize);
  h(0, kDn) = 1.0;
  h(1, kDe) = 1.0;
  h(0, kVn) = dt_move;
  h(1, kVe) = dt_move;
  VecZ z = nominal_.d_ne_m + nominal_.v_ne_mps * dt_move - d_ne_m;
  const Mat2 s = h * p_ * h.transpose() + covariance_m2;
  const double d2 = z.dot(s.llt().solve(Vec2(z)));
  if (d2 > chi2_2dof_threshold(gate_alpha)) {
    report.rejected = 1;
    return report;
  }
  // R is full for a fix; the Joseph update below takes the diagonal, so decorrelate first.
  const Eigen::LLT<Mat2> llt(covariance_m2);
  const Mat2 l_inv = llt.matrixL().solve(Mat2::Identity());
  MatH hw = l_inv * h;
  VecZ zw = l_inv * z;
  VecZ rw = VecZ::Ones(2);
  joseph_update(hw, zw, rw, report);
  return report;
}

void WnsGpsFilter::joseph_update(const MatH& h, const VecZ& z, const VecZ& r_diag, UpdateReport& report) {
  const int m = static_cast<int>(h.rows());
  MatZ s = h * p_ * h.transpose();
  s.diagonal() += r_diag;
  const Eigen::LLT<MatZ> llt(s);
  if (llt.info() != Eigen::Success) {
    report.warnings.push_back("innovation covariance not positive definite: update skipped");
    return;
  }
  // K = P H^T S^-1, through the Cholesky factor of S.
  const MatK k = llt.solve(h * p_).transpose();
  const Vec9 dx = k * z;
  // Joseph form: P = (I - K H) P (I - K H)^T + K R K^T.
  const Mat9 ikh = Mat9::Identity() - k * h;
  p_ = ikh * p_ * ikh.transpose() + k * r_diag.asDiagonal() * k.transpose();
  p_ = (0.5 * (p_ + p_.transpose())).eval();
  report.used += m;
  report.nis = z.dot(llt.solve(z));
  report.nis_dof = m;
  correct(dx);
}

void WnsGpsFilter::correct(const Vec9& dx) { correct_nominal(nominal_, dx); }

Eigen::MatrixXd WnsGpsFilter::full_covariance() const {
  const Eigen::Index k = mp_m_.size();
  Eigen::MatrixXd p(kStateSize + k, kStateSize + k);
  p.topLeftCorner<kStateSize, kStateSize>() = p_;
  if (k == 0) return p;
  p.topRightCorner(kStateSize, k) = p_bm_;
  p.bottomLeftCorner(k, kStateSize) = p_bm_.transpose();
  p.bottomRightCorner(k, k) = p_mm_;
  return p;
}

SmootherNode WnsGpsFilter::node() const { return SmootherNode{nominal_, mp_m_, full_covariance()}; }

NavSolution solution_of(const WnsNominal& x, const Mat9& covariance, const LocalFrame& frame,
                        double protection_level_risk) {
  NavSolution s;
  s.t_s = x.t_s;
  s.d_ne_m = x.d_ne_m;
  s.position = frame.geodetic_from_moved(x.d_ne_m);
  s.v_ne_mps = x.v_ne_mps;
  s.heading_rad = x.heading_rad;
  s.step_length_m = x.step_length_m;
  s.step_length_correction_m = x.step_length_correction_m;
  s.gyro_bias_radps = x.gyro_bias_radps;
  s.clock_bias_m = x.clock_bias_m;
  s.clock_drift_mps = x.clock_drift_mps;
  s.covariance = covariance;
  s.protection_level_m = protection_level_m(covariance.block<2, 2>(kDn, kDn), protection_level_risk);
  return s;
}

NavSolution WnsGpsFilter::solution() const { return solution_of(nominal_, p_, frame_, options_.protection_level_risk); }

}  // namespace wns::nav

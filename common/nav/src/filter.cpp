#include "wns/nav/filter.hpp"

#include "wns/nav/chi2.hpp"
#include "wns/nav/measurement_model.hpp"

#include <Eigen/Cholesky>

#include <cmath>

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
  if (!(o.gate_alpha > 0.0 && o.gate_alpha < 1.0)) errors.push_back("gate_alpha must lie in (0, 1)");
  return errors;
}

WnsGpsFilter::WnsGpsFilter(const FilterOptions& options, const LocalFrame& frame, const FilterStart& start)
    : options_(options), frame_(frame), pseudorange_gate_(chi2_1dof_threshold(options.gate_alpha)) {
  nominal_.t_s = start.t_s;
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
  for (double v : {s.origin.lat_rad, s.origin.lon_rad, s.origin.height_m, x.t_s, x.d_ne_m.x(), x.d_ne_m.y(), x.v_ne_mps.x(),
                   x.v_ne_mps.y(), x.heading_rad, x.step_length_correction_m, x.gyro_bias_radps, x.clock_bias_m,
                   x.clock_drift_mps, x.step_length_m, x.step_frequency_hz, x.step_duration_s}) {
    if (!std::isfinite(v)) {
      errors.push_back("a non-finite nominal state or origin");
      break;
    }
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
      p_mm_(snapshot.multipath_cov) {}

FilterSnapshot WnsGpsFilter::snapshot() const {
  FilterSnapshot s;
  s.origin = frame_.origin();
  s.nominal = nominal_;
  s.covariance = p_;
  s.multipath_keys = mp_key_;
  s.multipath_m = mp_m_;
  s.multipath_cross = p_bm_;
  s.multipath_cov = p_mm_;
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
  nominal_ = mechanize_step(nominal_, step);
  const StepMotion motion = step_motion(before, nominal_);
  Mat9 phi;
  Mat9 qd;
  if (options_.discretization == Discretization::kPaperContinuous) {
    paper_discrete_transition(motion, options_.noise, phi, qd);
  } else {
    exact_step_transition(motion, options_.noise, phi, qd);
  }
  // (16) discretized: P_k = Phi P Phi^T + Qd.
  p_ = phi * p_ * phi.transpose() + qd;
  p_ = 0.5 * (p_ + p_.transpose());
  if (mp_m_.size() > 0) {
    // m_k = a m_{k-1} + w, a = exp(-dt / tau), var(w) = sigma^2 (1 - a^2).
    const double a = std::exp(-motion.dt_s / options_.multipath_correlation_s);
    const double sigma2 = options_.multipath_sigma_m * options_.multipath_sigma_m;
    mp_m_ *= a;
    p_bm_ = phi * p_bm_ * a;
    p_mm_ *= a * a;
    p_mm_.diagonal().array() += sigma2 * (1.0 - a * a);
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
  for (const GnssEpoch& e : stale) {
    const UpdateReport r = apply_epoch(e);
    report.used += r.used;
    report.rejected += r.rejected;
    report.rejected_prns.insert(report.rejected_prns.end(), r.rejected_prns.begin(), r.rejected_prns.end());
  }
  if (!stale.empty()) {
    report.warnings.push_back(std::to_string(stale.size()) + " held epochs applied without a step (standing)");
  }
  const UpdateReport now = apply_epoch(epoch);
  report.t_s = now.t_s;
  report.used += now.used;
  report.rejected += now.rejected;
  report.rejected_prns.insert(report.rejected_prns.end(), now.rejected_prns.begin(), now.rejected_prns.end());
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

UpdateReport WnsGpsFilter::apply_epoch(const GnssEpoch& epoch) {
  UpdateReport report;
  report.t_s = epoch.t_s;
  const double dt_clock = epoch.t_s - nominal_.t_s;
  const double dt_move = lever_s(epoch.t_s);
  if (dt_clock < -nominal_.step_duration_s - 1e-9) {
    report.warnings.push_back("epoch older than the last step interval: ignored");
    return report;
  }
  const EpochPoint point = epoch_point(frame_, nominal_, dt_move, dt_clock);
  const Eigen::Matrix2d q_clock = clock_process_noise(options_.noise, std::abs(dt_clock));
  const Geodetic g_user = frame_.geodetic_from_moved(point.d_ne_m);
  const Vec3 down = down_unit_ecef(g_user.lat_rad, g_user.lon_rad);

  const int n_rows_max = static_cast<int>(epoch.satellites.size()) * (options_.use_doppler ? 2 : 1);
  if (n_rows_max > kMaxSatellites) {
    report.warnings.push_back("epoch with more measurements than " + std::to_string(kMaxSatellites) +
                              ": only the first ones used");
  }
  MatH h(std::min(n_rows_max, static_cast<int>(kMaxSatellites)), kStateSize);
  VecZ z(h.rows());
  VecZ r(h.rows());
  int n = 0;
  std::vector<int> mp_col;
  // Per-measurement gate: z^2 / (H P H^T + R) <= chi2_1(1 - alpha), against the prior.
  const auto gate_and_add = [&](const LinearizedMeasurement& m, double measured, double variance, int mp) {
    double zi = m.predicted - measured;  // (29) z = rho_WNS - rho_GPS
    double s_ii = m.h * p_ * m.h.transpose() + variance;
    if (mp >= 0) {
      zi += mp_m_(mp);
      s_ii += 2.0 * m.h.dot(p_bm_.col(mp)) + p_mm_(mp, mp);
    }
    if (zi * zi / s_ii > pseudorange_gate_) return false;
    h.row(n) = m.h;
    z(n) = zi;
    r(n) = variance;
    mp_col.push_back(mp);
    ++n;
    return true;
  };
  for (const SatelliteMeasurement& sat : epoch.satellites) {
    if (n >= h.rows()) break;
    if (!std::isfinite(sat.pseudorange_m) || !sat.r_sat_ecef_m.allFinite()) {
      report.warnings.push_back("satellite " + std::to_string(sat.prn) + ": non-finite measurement ignored");
      continue;
    }
    const LinearizedMeasurement pr = pseudorange_measurement(point, sat);
    double sigma = options_.pseudorange_sigma_m;
    if (options_.elevation_weighting) {
      const double el = sat.elevation_rad >= 0.0 ? sat.elevation_rad : std::asin(pr.geometry.los_sat_to_user.dot(down));
      sigma /= std::max(std::sin(el), 0.1);
    }
    const int mp = options_.multipath_states ? multipath_index(sat.system, sat.prn) : -1;
    if (!gate_and_add(pr, sat.pseudorange_m, sigma * sigma + q_clock(0, 0), mp)) {
      ++report.rejected;
      report.rejected_prns.push_back(sat.prn);
      continue;
    }
    if (options_.use_doppler && sat.has_doppler && n < h.rows()) {
      const double var = options_.pseudorange_rate_sigma_mps * options_.pseudorange_rate_sigma_mps + q_clock(1, 1);
      if (!gate_and_add(pseudorange_rate_measurement(point, nominal_, sat), sat.pseudorange_rate_mps, var, -1)) {
        ++report.rejected;
      }
    }
  }
  if (n == 0) return report;
  h.conservativeResize(n, kStateSize);
  z.conservativeResize(n);
  r.conservativeResize(n);
  if (mp_m_.size() > 0) {
    joseph_update_augmented(h, mp_col, z, r, report);
  } else {
    joseph_update(h, z, r, report);
  }
  return report;
}

int WnsGpsFilter::multipath_index(char system, int prn) {
  const int key = system * 1000 + prn;
  for (std::size_t i = 0; i < mp_key_.size(); ++i) {
    if (mp_key_[i] == key) return static_cast<int>(i);
  }
  const auto k = static_cast<Eigen::Index>(mp_key_.size());
  mp_key_.push_back(key);
  mp_m_.conservativeResize(k + 1);
  mp_m_(k) = 0.0;
  p_bm_.conservativeResize(kStateSize, k + 1);
  p_bm_.col(k).setZero();
  p_mm_.conservativeResize(k + 1, k + 1);
  p_mm_.row(k).setZero();
  p_mm_.col(k).setZero();
  p_mm_(k, k) = options_.multipath_sigma_m * options_.multipath_sigma_m;
  return static_cast<int>(k);
}

void WnsGpsFilter::joseph_update_augmented(const MatH& h, const std::vector<int>& mp_col, const VecZ& z,
                                           const VecZ& r_diag, UpdateReport& report) {
  const Eigen::Index nb = kStateSize;
  const Eigen::Index nm = mp_m_.size();
  const Eigen::Index m = h.rows();
  Eigen::MatrixXd p(nb + nm, nb + nm);
  p << p_, p_bm_, p_bm_.transpose(), p_mm_;
  Eigen::MatrixXd hf = Eigen::MatrixXd::Zero(m, nb + nm);
  hf.leftCols(nb) = h;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (mp_col[static_cast<std::size_t>(i)] >= 0) hf(i, nb + mp_col[static_cast<std::size_t>(i)]) = 1.0;
  }
  Eigen::MatrixXd s = hf * p * hf.transpose();
  s.diagonal() += r_diag;
  const Eigen::LLT<Eigen::MatrixXd> llt(s);
  if (llt.info() != Eigen::Success) {
    report.warnings.push_back("innovation covariance not positive definite: update skipped");
    return;
  }
  const Eigen::MatrixXd k = llt.solve(hf * p).transpose();
  const Eigen::VectorXd dx = k * z;
  const Eigen::MatrixXd ikh = Eigen::MatrixXd::Identity(nb + nm, nb + nm) - k * hf;
  p = ikh * p * ikh.transpose() + k * r_diag.asDiagonal() * k.transpose();
  p = 0.5 * (p + p.transpose());
  p_ = p.topLeftCorner(nb, nb);
  p_bm_ = p.topRightCorner(nb, nm);
  p_mm_ = p.bottomRightCorner(nm, nm);
  report.used += static_cast<int>(m);
  report.nis = z.dot(llt.solve(Eigen::VectorXd(z)));
  report.nis_dof = static_cast<int>(m);
  correct(dx.head<kStateSize>());
  mp_m_ -= dx.tail(nm);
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
  p_ = 0.5 * (p_ + p_.transpose());
  report.used += m;
  report.nis = z.dot(llt.solve(z));
  report.nis_dof = m;
  correct(dx);
}

void WnsGpsFilter::correct(const Vec9& dx) {
  // Closed loop: nominal minus error, the residual gyro bias added to the compensated one.
  nominal_.d_ne_m -= dx.segment<2>(kDn);
  nominal_.v_ne_mps -= dx.segment<2>(kVn);
  nominal_.heading_rad -= dx(kPsi);
  nominal_.step_length_correction_m += dx(kL);
  nominal_.step_length_m -= dx(kL);
  nominal_.gyro_bias_radps += dx(kEps);
  nominal_.clock_bias_m -= dx(kCb);
  nominal_.clock_drift_mps -= dx(kCd);
}

NavSolution WnsGpsFilter::solution() const {
  NavSolution s;
  s.t_s = nominal_.t_s;
  s.d_ne_m = nominal_.d_ne_m;
  s.position = frame_.geodetic_from_moved(nominal_.d_ne_m);
  s.v_ne_mps = nominal_.v_ne_mps;
  s.heading_rad = nominal_.heading_rad;
  s.step_length_m = nominal_.step_length_m;
  s.step_length_correction_m = nominal_.step_length_correction_m;
  s.gyro_bias_radps = nominal_.gyro_bias_radps;
  s.clock_bias_m = nominal_.clock_bias_m;
  s.clock_drift_mps = nominal_.clock_drift_mps;
  s.covariance = p_;
  return s;
}

}  // namespace wns::nav

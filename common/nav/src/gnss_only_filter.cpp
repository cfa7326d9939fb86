#include "wns/nav/gnss_only_filter.hpp"

#include "wns/nav/chi2.hpp"
#include "wns/nav/geodesy.hpp"
#include "wns/nav/range_model.hpp"

#include <algorithm>
#include <cmath>

namespace wns::nav {

std::string validate(const GnssOnlyOptions& o) {
  if (o.systems.empty()) return "systems: empty";
  for (std::size_t i = 0; i < o.systems.size(); ++i) {
    if (o.systems.find(o.systems[i]) != i) return std::string("systems: '") + o.systems[i] + "' given twice";
  }
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(o.accel_psd_horizontal_m2ps3)) return "accel_psd_horizontal_m2ps3: must be > 0";
  if (!positive(o.accel_psd_vertical_m2ps3)) return "accel_psd_vertical_m2ps3: must be > 0";
  if (!positive(o.clock_bias_psd_m2ps)) return "clock_bias_psd_m2ps: must be > 0";
  if (!positive(o.clock_drift_psd_m2ps3)) return "clock_drift_psd_m2ps3: must be > 0";
  if (!positive(o.pseudorange_sigma_m)) return "pseudorange_sigma_m: must be > 0";
  if (!positive(o.pseudorange_rate_sigma_mps)) return "pseudorange_rate_sigma_mps: must be > 0";
  if (!(o.gate_alpha > 0.0 && o.gate_alpha < 1.0)) return "gate_alpha: must be in (0, 1)";
  if (!positive(o.init_velocity_sigma_mps)) return "init_velocity_sigma_mps: must be > 0";
  if (!positive(o.init_clock_drift_sigma_mps)) return "init_clock_drift_sigma_mps: must be > 0";
  if (!positive(o.max_gap_s)) return "max_gap_s: must be > 0";
  return std::string();
}

GnssOnlyFilter::GnssOnlyFilter(const GnssOnlyOptions& options)
    : o_(options), gate_(chi2_1dof_threshold(options.gate_alpha)) {
  const int n = kFirstBias + static_cast<int>(o_.systems.size());
  x_ = Eigen::VectorXd::Zero(n);
  p_ = Eigen::MatrixXd::Zero(n, n);
}

int GnssOnlyFilter::bias_index(char system) const {
  const std::size_t k = o_.systems.find(system);
  return k == std::string::npos ? -1 : kFirstBias + static_cast<int>(k);
}

void GnssOnlyFilter::start(double t_s, const Vec3& r_ecef_m, const Eigen::Matrix3d& position_covariance_m2,
                           const std::string& solved_systems, const Eigen::VectorXd& biases_m, double bias_sigma_m,
                           double unsolved_bias_sigma_m) {
  x_.setZero();
  p_.setZero();
  x_.segment<3>(kRx) = r_ecef_m;
  p_.block<3, 3>(kRx, kRx) = position_covariance_m2;
  p_.block<3, 3>(kVx, kVx) = Eigen::Matrix3d::Identity() * o_.init_velocity_sigma_mps * o_.init_velocity_sigma_mps;
  p_(kDrift, kDrift) = o_.init_clock_drift_sigma_mps * o_.init_clock_drift_sigma_mps;
  const double first = biases_m.size() > 0 ? biases_m(0) : 0.0;
  for (std::size_t i = 0; i < o_.systems.size(); ++i) {
    const int k = kFirstBias + static_cast<int>(i);
    const std::size_t j = solved_systems.find(o_.systems[i]);
    const bool solved = j != std::string::npos && static_cast<Eigen::Index>(j) < biases_m.size();
    x_(k) = solved ? biases_m(static_cast<Eigen::Index>(j)) : first;
    const double sigma = solved ? bias_sigma_m : unsolved_bias_sigma_m;
    p_(k, k) = sigma * sigma;
  }
  t_s_ = t_s;
  started_ = true;
}

// Phi over dt: r += v dt; every clock bias += drift dt (Groves 9.147-9.148).
Eigen::MatrixXd GnssOnlyFilter::transition(double dt_s) const {
  const Eigen::Index n = x_.size();
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(n, n);
  phi.block<3, 3>(kRx, kVx) = Eigen::Matrix3d::Identity() * dt_s;
  for (Eigen::Index k = kFirstBias; k < n; ++k) phi(k, kDrift) = dt_s;
  return phi;
}

// Q over dt for white acceleration of PSD S_a (ECEF, from the NED PSDs at the
// current position) and the two-state clock with PSDs S_b (bias) and S_d
// (drift) (Groves 9.152):
//   Q_rr = S_a dt^3/3, Q_rv = S_a dt^2/2, Q_vv = S_a dt;
//   Q_bb = S_b dt + S_d dt^3/3, Q_bd = S_d dt^2/2, Q_dd = S_d dt.
// The drift is common to every system, so two systems' biases share its
// S_d dt^3/3; their own white parts are independent.
Eigen::MatrixXd GnssOnlyFilter::process_noise(double dt_s) const {
  const Eigen::Index n = x_.size();
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, n);
  const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(geodetic_from_ecef(x_.segment<3>(kRx)));
  const Eigen::Matrix3d s_a =
      ned.transpose() *
      Eigen::Vector3d(o_.accel_psd_horizontal_m2ps3, o_.accel_psd_horizontal_m2ps3, o_.accel_psd_vertical_m2ps3)
          .asDiagonal() *
      ned;
  const double dt2 = dt_s * dt_s;
  const double dt3 = dt2 * dt_s;
  q.block<3, 3>(kRx, kRx) = s_a * dt3 / 3.0;
  q.block<3, 3>(kRx, kVx) = s_a * dt2 / 2.0;
  q.block<3, 3>(kVx, kRx) = s_a * dt2 / 2.0;
  q.block<3, 3>(kVx, kVx) = s_a * dt_s;
  const double sd = o_.clock_drift_psd_m2ps3;
  q(kDrift, kDrift) = sd * dt_s;
  for (Eigen::Index k = kFirstBias; k < n; ++k) {
    q(k, kDrift) = q(kDrift, k) = sd * dt2 / 2.0;
    for (Eigen::Index j = kFirstBias; j < n; ++j) q(k, j) = sd * dt3 / 3.0;
    q(k, k) += o_.clock_bias_psd_m2ps * dt_s;
  }
  return q;
}

void GnssOnlyFilter::predict(double dt_s) {
  if (dt_s <= 0.0) return;
  const Eigen::MatrixXd phi = transition(dt_s);
  x_ = phi * x_;
  p_ = phi * p_ * phi.transpose() + process_noise(dt_s);
}

bool GnssOnlyFilter::update(const Eigen::RowVectorXd& h, double innovation, double variance) {
  const Eigen::VectorXd ph = p_ * h.transpose();
  const double s = h.dot(ph) + variance;
  if (!(s > 0.0) || innovation * innovation / s > gate_) return false;
  const Eigen::VectorXd k = ph / s;
  x_ += k * innovation;
  // Joseph form: P = (I - K H) P (I - K H)' + K R K'.
  const Eigen::Index n = x_.size();
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(n, n) - k * h;
  p_ = a * p_ * a.transpose() + k * variance * k.transpose();
  return true;
}

GnssOnlyFilter::Row GnssOnlyFilter::pseudorange_row(const Eigen::VectorXd& x, int bias_index,
                                                    const SatelliteMeasurement& m) {
  const RangeGeometry g = range_geometry(m.r_sat_ecef_m, x.segment<3>(kRx));
  Row r;
  r.h = Eigen::RowVectorXd::Zero(x.size());
  r.h.segment<3>(kRx) = g.los_sat_to_user.transpose();
  r.h(bias_index) = 1.0;
  r.predicted = predicted_pseudorange_m(g, x(bias_index), m.sat_clock_m, m.extra_delay_m);
  return r;
}

GnssOnlyFilter::Row GnssOnlyFilter::rate_row(const Eigen::VectorXd& x, const SatelliteMeasurement& m) {
  const RangeGeometry g = range_geometry(m.r_sat_ecef_m, x.segment<3>(kRx));
  Row r;
  r.h = Eigen::RowVectorXd::Zero(x.size());
  r.h.segment<3>(kVx) = g.los_sat_to_user.transpose();
  r.h(kDrift) = 1.0;
  r.predicted = predicted_pseudorange_rate_mps(g, m.v_sat_ecef_mps, x.segment<3>(kVx), x(kDrift));
  return r;
}

// sigma / sin(el) when weighting by elevation and the elevation is known.
double GnssOnlyFilter::pseudorange_sigma_m(const SatelliteMeasurement& m) const {
  const bool weigh = o_.elevation_weighting && m.elevation_rad > 0.0;
  return o_.pseudorange_sigma_m / (weigh ? std::sin(m.elevation_rad) : 1.0);
}

double GnssOnlyFilter::rate_sigma_mps(const SatelliteMeasurement& m) const {
  const bool weigh = o_.elevation_weighting && m.elevation_rad > 0.0;
  return o_.pseudorange_rate_sigma_mps / (weigh ? std::sin(m.elevation_rad) : 1.0);
}

void GnssOnlyFilter::absorb_clock_jump(const GnssEpoch& epoch, GnssOnlyReport& rep) {
  std::vector<double> residuals;
  int outside = 0;
  for (const SatelliteMeasurement& m : epoch.satellites) {
    const int b = bias_index(m.system);
    if (b < 0) continue;
    const Row row = pseudorange_row(x_, b, m);
    const double v = m.pseudorange_m - row.predicted;
    const double sigma = pseudorange_sigma_m(m);
    const double s = row.h * p_ * row.h.transpose() + sigma * sigma;
    if (v * v / s > gate_) ++outside;
    residuals.push_back(v);
  }
  const int n = static_cast<int>(residuals.size());
  if (n < 2 || outside * 2 <= n) return;
  std::nth_element(residuals.begin(), residuals.begin() + n / 2, residuals.end());
  const double jump = residuals[static_cast<std::size_t>(n / 2)];
  for (Eigen::Index k = kFirstBias; k < x_.size(); ++k) {
    x_(k) += jump;
    p_(k, k) += jump * jump;
  }
  rep.clock_jump = true;
  rep.clock_jump_m = jump;
}

GnssOnlyReport GnssOnlyFilter::on_epoch(double t_s, const GnssEpoch& epoch) {
  GnssOnlyReport rep;
  if (!started_) {
    rep.restart_needed = true;
    rep.warnings.push_back("not started");
    return rep;
  }
  const double dt = t_s - t_s_;
  if (dt > o_.max_gap_s || dt < 0.0) {
    rep.restart_needed = true;
    rep.warnings.push_back("gap of " + std::to_string(dt) + " s since the last epoch");
    return rep;
  }
  predict(dt);
  t_s_ = t_s;
  absorb_clock_jump(epoch, rep);
  for (const SatelliteMeasurement& m : epoch.satellites) {
    const int b = bias_index(m.system);
    if (b < 0) {
      ++rep.skipped_system;
      continue;
    }
    const Row row = pseudorange_row(x_, b, m);
    const double sigma = pseudorange_sigma_m(m);
    if (update(row.h, m.pseudorange_m - row.predicted, sigma * sigma)) {
      ++rep.pseudoranges_used;
    } else {
      ++rep.pseudoranges_rejected;
    }
  }
  if (o_.use_doppler) {
    for (const SatelliteMeasurement& m : epoch.satellites) {
      if (!m.has_doppler || bias_index(m.system) < 0) continue;
      const Row row = rate_row(x_, m);
      const double sigma = rate_sigma_mps(m);
      if (update(row.h, m.pseudorange_rate_mps - row.predicted, sigma * sigma)) {
        ++rep.rates_used;
      } else {
        ++rep.rates_rejected;
      }
    }
  }
  // Most pseudoranges out of their gates after any clock jump was taken in is
  // a wrong state, not a set of faulty satellites: the caller restarts.
  const int tested = rep.pseudoranges_used + rep.pseudoranges_rejected;
  if (tested >= 4 && rep.pseudoranges_rejected * 2 > tested) {
    rep.restart_needed = true;
    rep.warnings.push_back(std::to_string(rep.pseudoranges_rejected) + " of " + std::to_string(tested) +
                           " pseudoranges rejected");
  }
  return rep;
}

}  // namespace wns::nav

#include "wns/nav/gnss_only_filter.hpp"

#include "clock_step.hpp"

#include "wns/nav/chi2.hpp"
#include "wns/nav/geodesy.hpp"
#include "wns/nav/range_model.hpp"

#include <Eigen/Cholesky>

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
  if (!positive(o.band_bias_init_sigma_m)) return "band_bias_init_sigma_m: must be > 0";
  if (!(o.band_bias_psd_m2ps >= 0.0)) return "band_bias_psd_m2ps: must be >= 0";
  if (!(o.iono_init_sigma.array() >= 0.0).all()) return "iono_init_sigma: must be >= 0";
  if (!(o.iono_psd.array() >= 0.0).all()) return "iono_psd: must be >= 0";
  if (!(o.phase_sigma_a_m >= 0.0) || !(o.phase_sigma_b_m >= 0.0) || !positive(o.phase_sigma_a_m + o.phase_sigma_b_m))
    return "phase_sigma_a_m, phase_sigma_b_m: must be >= 0, not both 0";
  if (!(o.phase_delay_rate_sigma_mps >= 0.0)) return "phase_delay_rate_sigma_mps: must be >= 0";
  if (!positive(o.satellite_error_tau_s)) return "satellite_error_tau_s: must be > 0";
  if (!positive(o.satellite_error_reuse_s)) return "satellite_error_reuse_s: must be > 0";
  if (!positive(o.clock_reset_bias_sigma_m)) return "clock_reset_bias_sigma_m: must be > 0";
  if (const std::string e = validate(o.code_noise); !e.empty()) return "code_noise: " + e;
  if (const std::string e = validate(o.rate_noise); !e.empty()) return "rate_noise: " + e;
  return std::string();
}

GnssOnlyFilter::GnssOnlyFilter(const GnssOnlyOptions& options)
    : o_(options),
      gate_(chi2_1dof_threshold(options.gate_alpha)),
      code_noise_(options.code_noise),
      rate_noise_(options.rate_noise) {
  int n = kFirstBias + static_cast<int>(o_.systems.size());
  if ((o_.iono_init_sigma.array() > 0.0).any()) {
    iono_index_ = n;
    n += kMaxIonoParameters;
  }
  first_appended_state_ = n;
  for (std::size_t d = 0; d < block_gates_.size(); ++d)
    block_gates_[d] = chi2_quantile(static_cast<int>(d) + 1, 1.0 - o_.gate_alpha);
  x_ = Eigen::VectorXd::Zero(n);
  p_ = Eigen::MatrixXd::Zero(n, n);
}

double GnssOnlyFilter::block_gate(int dof) const {
  if (dof >= 1 && dof <= static_cast<int>(block_gates_.size())) return block_gates_[static_cast<std::size_t>(dof - 1)];
  return chi2_quantile(dof, 1.0 - o_.gate_alpha);
}

// A key of what an appended state is, packed so that the lookups (a dozen per satellite and epoch) scan
// one integer per state.
std::uint64_t GnssOnlyFilter::Appended::key(bool satellite_error, char system, int id, int band) {
  return (static_cast<std::uint64_t>(satellite_error) << 56) |
         (static_cast<std::uint64_t>(static_cast<unsigned char>(system)) << 48) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(id)) << 16) |
         static_cast<std::uint64_t>(static_cast<std::uint16_t>(band));
}

int GnssOnlyFilter::appended_index(bool satellite_error, char system, int id, int band) const {
  const std::uint64_t key = Appended::key(satellite_error, system, id, band);
  for (std::size_t k = 0; k < appended_keys_.size(); ++k) {
    if (appended_keys_[k] == key) return first_appended_state_ + static_cast<int>(k);
  }
  return -1;
}

int GnssOnlyFilter::band_bias_index(char system, int band) const { return appended_index(false, system, band, -1); }

int GnssOnlyFilter::satellite_error_index(char system, int prn, int band) const {
  return appended_index(true, system, prn, band);
}

void GnssOnlyFilter::append_state(const Appended& a, double variance) {
  appended_.push_back(a);
  appended_keys_.push_back(Appended::key(a.satellite_error, a.system, a.id, a.band));
  const Eigen::Index n = x_.size();
  x_.conservativeResize(n + 1);
  x_(n) = 0.0;
  p_.conservativeResize(n + 1, n + 1);
  p_.row(n).setZero();
  p_.col(n).setZero();
  p_(n, n) = variance;
  if (cross_.rows() == n) {
    cross_.conservativeResize(n + 1, Eigen::NoChange);
    cross_.row(n).setZero();  // a new state is independent of the previous epoch's
  }
}

int GnssOnlyFilter::bias_index(char system) const {
  const std::size_t k = o_.systems.find(system);
  return k == std::string::npos ? -1 : kFirstBias + static_cast<int>(k);
}

void GnssOnlyFilter::start(double t_s, const Vec3& r_ecef_m, const Eigen::Matrix3d& position_covariance_m2,
                           const std::string& solved_systems, const Eigen::VectorXd& biases_m, double bias_sigma_m,
                           double unsolved_bias_sigma_m) {
  appended_.clear();
  appended_keys_.clear();
  x_ = Eigen::VectorXd::Zero(first_appended_state_);
  p_ = Eigen::MatrixXd::Zero(first_appended_state_, first_appended_state_);
  cross_.resize(0, 0);
  if (iono_index_ >= 0) {
    p_.block<kMaxIonoParameters, kMaxIonoParameters>(iono_index_, iono_index_) =
        Eigen::Matrix3d(o_.iono_init_sigma.array().square().matrix().asDiagonal());
  }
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

// Phi over dt: r += v dt; every clock bias += drift dt (Groves 9.147-9.148);
// q and the band biases are random walks (Phi = 1); (S5) a satellite's error
// is first-order Gauss-Markov, Phi = exp(-dt / tau).
Eigen::MatrixXd GnssOnlyFilter::transition(double dt_s) const {
  Eigen::MatrixXd phi = Eigen::MatrixXd::Identity(x_.size(), x_.size());
  transition_rows(phi, dt_s);
  return phi;
}

// Q over dt for white acceleration of PSD S_a (ECEF, from the NED PSDs at the
// current position) and the two-state clock with PSDs S_b (bias) and S_d
// (drift) (Groves 9.152):
//   Q_rr = S_a dt^3/3, Q_rv = S_a dt^2/2, Q_vv = S_a dt;
//   Q_bb = S_b dt + S_d dt^3/3, Q_bd = S_d dt^2/2, Q_dd = S_d dt.
// The drift is common to every system, so two systems' biases share its
// S_d dt^3/3; their own white parts are independent. Random walks of PSD S:
// Q = S dt (q, band biases).
Eigen::MatrixXd GnssOnlyFilter::process_noise(double dt_s) const {
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(x_.size(), x_.size());
  add_process_noise(q, dt_s);
  return q;
}

// q += Q(dt): Q's nonzero entries only (a dense Q would be most of a prediction's cost).
void GnssOnlyFilter::add_process_noise(Eigen::Ref<Eigen::MatrixXd> q, double dt_s) const {
  const Eigen::Index clocks_end = kFirstBias + static_cast<Eigen::Index>(o_.systems.size());
  const Eigen::Matrix3d ned = LocalFrame::ned_from_ecef_rotation(geodetic_from_ecef(x_.segment<3>(kRx)));
  const Eigen::Matrix3d s_a =
      ned.transpose() *
      Eigen::Vector3d(o_.accel_psd_horizontal_m2ps3, o_.accel_psd_horizontal_m2ps3, o_.accel_psd_vertical_m2ps3)
          .asDiagonal() *
      ned;
  const double dt2 = dt_s * dt_s;
  const double dt3 = dt2 * dt_s;
  q.block<3, 3>(kRx, kRx) += s_a * dt3 / 3.0;
  q.block<3, 3>(kRx, kVx) += s_a * dt2 / 2.0;
  q.block<3, 3>(kVx, kRx) += s_a * dt2 / 2.0;
  q.block<3, 3>(kVx, kVx) += s_a * dt_s;
  const double sd = o_.clock_drift_psd_m2ps3;
  q(kDrift, kDrift) += sd * dt_s;
  for (Eigen::Index k = kFirstBias; k < clocks_end; ++k) {
    q(k, kDrift) += sd * dt2 / 2.0;
    q(kDrift, k) += sd * dt2 / 2.0;
    for (Eigen::Index j = kFirstBias; j < clocks_end; ++j) q(k, j) += sd * dt3 / 3.0;
    q(k, k) += o_.clock_bias_psd_m2ps * dt_s;
  }
  if (iono_index_ >= 0) {
    for (int m = 0; m < kMaxIonoParameters; ++m) q(iono_index_ + m, iono_index_ + m) += o_.iono_psd(m) * dt_s;
  }
  // (S5) Q = sigma^2 (1 - Phi^2) keeps a satellite error's variance at sigma^2.
  const double decay = std::exp(-dt_s / o_.satellite_error_tau_s);
  for (std::size_t k = 0; k < appended_.size(); ++k) {
    const Eigen::Index j = first_appended_state_ + static_cast<Eigen::Index>(k);
    const Appended& a = appended_[k];
    q(j, j) += a.satellite_error ? a.sigma_m * a.sigma_m * (1.0 - decay * decay) : o_.band_bias_psd_m2ps * dt_s;
  }
}

// Phi applied to the rows of m, m <- Phi m, through its structure: O(n) per column.
void GnssOnlyFilter::transition_rows(Eigen::Ref<Eigen::MatrixXd> m, double dt_s) const {
  const Eigen::Index clocks_end = kFirstBias + static_cast<Eigen::Index>(o_.systems.size());
  m.middleRows<3>(kRx) += dt_s * m.middleRows<3>(kVx);
  for (Eigen::Index k = kFirstBias; k < clocks_end; ++k) m.row(k) += dt_s * m.row(kDrift);
  const double decay = std::exp(-dt_s / o_.satellite_error_tau_s);
  for (std::size_t k = 0; k < appended_.size(); ++k) {
    if (appended_[k].satellite_error) m.row(first_appended_state_ + static_cast<Eigen::Index>(k)) *= decay;
  }
}

// x <- Phi x, cross = Phi P, P <- Phi P Phi^T + Q, without forming Phi.
void GnssOnlyFilter::predict(double dt_s) {
  if (dt_s <= 0.0) {
    cross_ = p_;
    return;
  }
  transition_rows(x_, dt_s);
  cross_ = p_;
  transition_rows(cross_, dt_s);
  p_ = cross_.transpose();    // (Phi P)^T = P Phi^T
  transition_rows(p_, dt_s);  // Phi (Phi P)^T = Phi P Phi^T
  add_process_noise(p_, dt_s);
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

GnssOnlyFilter::RateRow GnssOnlyFilter::rate_at(const Eigen::VectorXd& x, const SatelliteMeasurement& m) {
  const RangeGeometry g = range_geometry(m.r_sat_ecef_m, x.segment<3>(kRx));
  RateRow r;
  r.h << g.los_sat_to_user, 1.0;
  r.predicted = predicted_pseudorange_rate_mps(g, m.v_sat_ecef_mps, x.segment<3>(kVx), x(kDrift));
  return r;
}

GnssOnlyFilter::Row GnssOnlyFilter::rate_row(const Eigen::VectorXd& x, const SatelliteMeasurement& m) {
  static_assert(kDrift == kVx + 3, "the rate rows' states are contiguous");
  const RateRow rate = rate_at(x, m);
  Row r;
  r.h = Eigen::RowVectorXd::Zero(x.size());
  r.h.segment<4>(kVx) = rate.h.transpose();
  r.predicted = rate.predicted;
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

void GnssOnlyFilter::prefit_codes(const GnssEpoch& epoch, std::vector<double>& v, std::vector<double>& s) const {
  for (const SatelliteMeasurement& m : epoch.satellites) {
    const int b = bias_index(m.system);
    if (b < 0) continue;
    const Row row = pseudorange_row(x_, b, m);
    const double sigma = pseudorange_sigma_m(m);
    v.push_back(m.pseudorange_m - row.predicted);
    s.push_back(row.h * p_ * row.h.transpose() + code_noise_.scale() * sigma * sigma);
  }
}

void GnssOnlyFilter::absorb_clock_jump(std::vector<double> v, const std::vector<double>& s, GnssOnlyReport& rep) {
  const std::optional<double> step = common_clock_step(std::move(v), s, gate_);
  if (!step) return;
  const double jump = *step;
  const Eigen::Index clocks_end = kFirstBias + static_cast<Eigen::Index>(o_.systems.size());
  for (Eigen::Index k = kFirstBias; k < clocks_end; ++k) {
    x_(k) += jump;
    p_(k, k) += jump * jump;
  }
  rep.clock_jump = true;
  rep.clock_jump_m = jump;
}

bool GnssOnlyFilter::check_start(double t_s, GnssOnlyReport& rep) {
  if (!started_) {
    rep.restart_needed = true;
    rep.warnings.push_back("not started");
    return false;
  }
  const double dt = t_s - t_s_;
  if (dt > o_.max_gap_s || dt < 0.0) {
    rep.restart_needed = true;
    rep.warnings.push_back("gap of " + std::to_string(dt) + " s since the last epoch");
    return false;
  }
  before_x_ = x_;
  before_p_ = p_;
  before_t_s_ = t_s_;
  predict(dt);  // and cov(x_k+1|k, x_k|k) = Phi P_k|k in cross_
  t_s_ = t_s;
  return true;
}

void GnssOnlyFilter::push_record() {
  if (!records_) return;
  mirror_lower();
  const Eigen::Index n = before_x_.size();
  records_->push_back(vector_joint_record(before_x_, before_p_, cross_.topRows(n), x_.head(n), p_.topLeftCorner(n, n)));
}

// A rate's row has entries only at the velocity and the drift (kVx..kDrift, contiguous): h P h' needs the
// 4 x 4 block of the covariance, from its lower triangle (S6).
void GnssOnlyFilter::prefit_rates(const std::vector<SatelliteMeasurement>& rates, std::vector<double>& v,
                                  std::vector<double>& s) const {
  if (!o_.use_doppler) return;
  const Eigen::Matrix4d c = p_.block<4, 4>(kVx, kVx).selfadjointView<Eigen::Lower>();
  for (const SatelliteMeasurement& m : rates) {
    if (!m.has_doppler || bias_index(m.system) < 0) continue;
    const RateRow row = rate_at(x_, m);
    const double sigma = rate_sigma_mps(m);
    v.push_back(m.pseudorange_rate_mps - row.predicted);
    s.push_back(row.h.dot(c * row.h) + sigma * sigma);
  }
}

std::vector<double> GnssOnlyFilter::prefit_rates(const std::vector<SatelliteMeasurement>& rates) const {
  std::vector<double> v;
  std::vector<double> s;
  prefit_rates(rates, v, s);
  return v;
}

// A receiver's oscillator can be several ppm off (1 ppm = 300 m/s of drift) where the start's prior is
// init_clock_drift_sigma_mps: the rates' common offset is taken into the drift as a clock step is into the
// biases (clock_step.hpp), so that a drift beyond its gate at the start does not keep every rate out.
void GnssOnlyFilter::absorb_drift_step(const std::vector<SatelliteMeasurement>& rates, GnssOnlyReport& rep) {
  std::vector<double> v;
  std::vector<double> s;
  prefit_rates(rates, v, s);
  const std::optional<double> step = common_clock_step(std::move(v), s, gate_);
  if (!step) return;
  x_(kDrift) += *step;
  p_(kDrift, kDrift) += *step * *step;
  rep.drift_step = true;
  rep.drift_step_mps = *step;
}

namespace {

// Most pseudoranges out of their gates after any clock jump was taken in is
// a wrong state, not a set of faulty satellites: the caller restarts.
void check_rejections(GnssOnlyReport& rep) {
  const int tested = rep.pseudoranges_used + rep.pseudoranges_rejected;
  if (tested >= 4 && rep.pseudoranges_rejected * 2 > tested) {
    rep.restart_needed = true;
    rep.warnings.push_back(std::to_string(rep.pseudoranges_rejected) + " of " + std::to_string(tested) +
                           " pseudoranges rejected");
  }
}

}  // namespace

// The biases take the median code residual J and a variance sigma_r^2 common to all of them (one step: their
// differences are hardware delays a reset leaves alone); the drift is a new state, independent of the
// previous epoch's (its row of cross_ is zero), centred on the median rate residual with its initial sigma.
// The medians keep one faulty range or rate from setting the clock the epoch's other measurements are gated on.
void GnssOnlyFilter::reset_clock(std::vector<double> code_v, std::vector<double> rate_v, GnssOnlyReport& rep) {
  const Eigen::Index first = kFirstBias;
  const Eigen::Index clocks = static_cast<Eigen::Index>(o_.systems.size());
  if (!code_v.empty()) x_.segment(first, clocks).array() += median(std::move(code_v));
  p_.block(first, first, clocks, clocks).array() += o_.clock_reset_bias_sigma_m * o_.clock_reset_bias_sigma_m;
  if (!rate_v.empty()) x_(kDrift) += median(std::move(rate_v));
  p_.row(kDrift).setZero();
  p_.col(kDrift).setZero();
  p_(kDrift, kDrift) = o_.init_clock_drift_sigma_mps * o_.init_clock_drift_sigma_mps;
  cross_.row(kDrift).setZero();
  rep.clock_reset = true;
}

// With adapt_noise, each code and rate goes to its noise scale (N1) with its innovation, and the scales are
// solved again (N2) for the next epoch.
GnssOnlyReport GnssOnlyFilter::on_epoch(double t_s, const GnssEpoch& epoch, const PhaseDifferences* phase) {
  GnssOnlyReport rep;
  if (!check_start(t_s, rep)) return rep;
  std::vector<double> v;
  std::vector<double> s;
  prefit_codes(epoch, v, s);
  if (epoch.clock_reset) {
    reset_clock(std::move(v), prefit_rates(epoch.satellites), rep);
  } else {
    absorb_clock_jump(std::move(v), s, rep);
  }
  if (phase) apply_phase_differences(*phase, t_s - before_t_s_, rep);
  push_record();
  const double scale = code_noise_.scale();  // 1 unless adapt_noise: only then is it refreshed
  for (const SatelliteMeasurement& m : epoch.satellites) {
    const int b = bias_index(m.system);
    if (b < 0) {
      ++rep.skipped_system;
      continue;
    }
    const Row row = pseudorange_row(x_, b, m);
    const double sigma = pseudorange_sigma_m(m);
    const double innovation = m.pseudorange_m - row.predicted;
    double hph = 0.0;
    if (update(row.h, {kRx, kRx + 1, kRx + 2, b}, innovation, scale * sigma * sigma, &hph)) {
      ++rep.pseudoranges_used;
    } else {
      ++rep.pseudoranges_rejected;
    }
    if (o_.adapt_noise) code_noise_.add(innovation, hph, sigma * sigma);
  }
  apply_rates(epoch.satellites, o_.adapt_noise, rep);
  mirror_lower();
  check_rejections(rep);
  if (o_.adapt_noise) {
    code_noise_.refresh();
    rate_noise_.refresh();
  }
  rep.code_noise_scale = code_noise_.scale();
  rep.rate_noise_scale = rate_noise_.scale();
  return rep;
}

void GnssOnlyFilter::add_band_biases(const MultiFrequencyEpoch& epoch) {
  for (const PointSatellite& s : epoch.satellites) {
    for (const PointCode& c : s.codes) {
      if (c.ionosphere_only || c.band_rank == 0 || band_bias_index(s.system, c.band) >= 0) continue;
      Appended a;
      a.system = s.system;
      a.id = c.band;
      append_state(a, o_.band_bias_init_sigma_m * o_.band_bias_init_sigma_m);
    }
  }
}

// (S5) A satellite keeps its state while it is seen; a new one takes a state
// left for satellite_error_reuse_s, restarted from its prior (x = 0, variance
// sigma^2, no covariance with any other state: the transition's row for it is
// 0, as a linear step of the smoother's record takes it), or a new state.
void GnssOnlyFilter::assign_satellite_error(char system, int prn, int band, double sigma_m) {
  const int have = satellite_error_index(system, prn, band);
  if (have >= 0) {
    Appended& a = appended_[static_cast<std::size_t>(have - first_appended_state_)];
    a.last_seen_s = t_s_;
    a.sigma_m = sigma_m;
    return;
  }
  const Appended a{true, system, prn, band, t_s_, sigma_m};
  const auto left = std::find_if(appended_.begin(), appended_.end(), [&](const Appended& b) {
    return b.satellite_error && t_s_ - b.last_seen_s > o_.satellite_error_reuse_s;
  });
  if (left == appended_.end()) {
    append_state(a, sigma_m * sigma_m);
    return;
  }
  *left = a;
  appended_keys_[static_cast<std::size_t>(left - appended_.begin())] = Appended::key(true, system, prn, band);
  const Eigen::Index j = first_appended_state_ + (left - appended_.begin());
  x_(j) = 0.0;
  p_.row(j).setZero();
  p_.col(j).setZero();
  p_(j, j) = sigma_m * sigma_m;
  cross_.row(j).setZero();
}

void GnssOnlyFilter::assign_satellite_errors(const MultiFrequencyEpoch& epoch) {
  if (!o_.satellite_error_states) return;
  for (std::size_t i = 0; i < epoch.satellites.size(); ++i) {
    const PointSatellite& sat = epoch.satellites[i];
    const PathModel& m = epoch.models[i];
    if (!m.usable || sat.codes.empty() || bias_index(sat.system) < 0) continue;
    if (m.common_sigma_m > 0.0) assign_satellite_error(sat.system, sat.prn, -1, m.common_sigma_m);
    for (std::size_t j = 0; j < sat.codes.size() && j < m.code_bias_sigma_m.size(); ++j) {
      if (m.code_bias_sigma_m[j] > 0.0 && !sat.codes[j].ionosphere_only)
        assign_satellite_error(sat.system, sat.prn, sat.codes[j].band, m.code_bias_sigma_m[j]);
    }
  }
}

// (S5) The white part of a satellite's model: without eps_i, and each code's sigma without its bias, where
// the filter holds them as states.
void GnssOnlyFilter::white_part(const PointSatellite& sat, const PathModel& m, PathModel& white) const {
  white = m;
  if (satellite_error_index(sat.system, sat.prn) >= 0) white.common_sigma_m = 0.0;
  for (std::size_t j = 0; j < sat.codes.size() && j < m.code_bias_sigma_m.size(); ++j) {
    if (satellite_error_index(sat.system, sat.prn, sat.codes[j].band) < 0) continue;
    const double b = m.code_bias_sigma_m[j];
    white.code_sigma_m[j] = std::sqrt(std::max(m.code_sigma_m[j] * m.code_sigma_m[j] - b * b, 1e-6));
  }
}

GnssOnlyFilter::Block GnssOnlyFilter::code_block(const Eigen::VectorXd& x, const PointSatellite& s,
                                                 const PathModel& m) const {
  Block b;
  code_block(x, s, m, b);
  return b;
}

void GnssOnlyFilter::code_block(const Eigen::VectorXd& x, const PointSatellite& s, const PathModel& m, Block& b) const {
  const RangeGeometry g = range_geometry(s.r_sat_ecef_m, x.segment<3>(kRx));
  const Eigen::Index n = static_cast<Eigen::Index>(s.codes.size());
  const int clock = bias_index(s.system);
  const int error = satellite_error_index(s.system, s.prn);
  b.predicted.resize(n);
  b.h.setZero(n, x.size());
  b.cols.assign({kRx, kRx + 1, kRx + 2, clock});
  if (iono_index_ >= 0) {
    for (int q = 0; q < kMaxIonoParameters; ++q) b.cols.push_back(iono_index_ + q);
  }
  const double iono_m = m.iono_ref_m +
                        (iono_index_ >= 0 ? m.iono_shape.dot(x.segment<kMaxIonoParameters>(iono_index_)) : 0.0);
  for (Eigen::Index j = 0; j < n; ++j) {
    const PointCode& c = s.codes[static_cast<std::size_t>(j)];
    const double ratio = kIonoReference_hz / c.frequency_hz;
    const double k = ratio * ratio;
    const int bias = band_bias_index(s.system, c.band);
    // (S1) with (S4): P = range + c_s + b_band - c (dt_sv - TGD_j) + T + k (I_model + g^T q).
    b.predicted(j) =
        predicted_pseudorange_m(g, x(clock) + (bias >= 0 ? x(bias) : 0.0), c.sat_clock_m, m.tropo_m + k * iono_m);
    b.h.block<1, 3>(j, kRx) = g.los_sat_to_user.transpose();
    b.h(j, clock) = 1.0;
    if (bias >= 0) {
      b.h(j, bias) = 1.0;
      b.cols.push_back(bias);
    }
    if (iono_index_ >= 0) b.h.block<1, kMaxIonoParameters>(j, iono_index_) = k * m.iono_shape.transpose();
    if (c.ionosphere_only) continue;
    // (S5): eps_i and the code's own bias as states.
    for (const int e : {error, satellite_error_index(s.system, s.prn, c.band)}) {
      if (e < 0) continue;
      b.predicted(j) += x(e);
      b.h(j, e) = 1.0;
      b.cols.push_back(e);
    }
  }
  std::sort(b.cols.begin(), b.cols.end());
  b.cols.erase(std::unique(b.cols.begin(), b.cols.end()), b.cols.end());
}

// Every block is linearized once, at the predicted state x0 (after any clock
// jump): a block applied after others takes the innovation z - h(x0) - H (x - x0).
GnssOnlyReport GnssOnlyFilter::on_epoch(double t_s, const MultiFrequencyEpoch& epoch, const PhaseDifferences* phase) {
  GnssOnlyReport rep;
  if (!check_start(t_s, rep)) return rep;
  add_band_biases(epoch);
  assign_satellite_errors(epoch);
  // The blocks' buffers are the filter's own, kept from epoch to epoch: an epoch allocates nothing once
  // the satellites' count and codes have been seen.
  std::size_t count = 0;
  std::vector<double> v;
  std::vector<double> s;
  v.reserve(epoch.satellites.size());
  s.reserve(epoch.satellites.size());
  for (std::size_t i = 0; i < epoch.satellites.size(); ++i) {
    const PointSatellite& sat = epoch.satellites[i];
    const PathModel& m = epoch.models[i];
    if (bias_index(sat.system) < 0) {
      ++rep.skipped_system;
      continue;
    }
    if (!m.usable || sat.codes.empty() || sat.codes.front().ionosphere_only ||
        m.code_sigma_m.size() != sat.codes.size())
      continue;
    if (prepared_.size() <= count) prepared_.resize(count + 1);
    Prepared& b = prepared_[count++];
    b.i = i;
    code_block(x_, sat, m, b.block);
    white_part(sat, m, white_);
    satellite_covariance(sat, white_, b.c);
    v.push_back(sat.codes.front().pseudorange_m - b.block.predicted(0));
    s.push_back(projected_variance(b.block, 0) + b.c(0, 0));
  }
  const Eigen::VectorXd x0 = x_;  // the linearization point, before any clock jump
  if (epoch.clock_reset) {
    reset_clock(std::move(v), prefit_rates(epoch.rates), rep);
  } else {
    absorb_clock_jump(std::move(v), s, rep);
  }
  if (phase) apply_phase_differences(*phase, t_s - before_t_s_, rep);
  push_record();
  // A jump moved only clock states, whose rows are 1: the linearization point moves with it.
  for (std::size_t k = 0; k < count; ++k) {
    Prepared& b = prepared_[k];
    const PointSatellite& sat = epoch.satellites[b.i];
    Eigen::VectorXd& nu = b.block.predicted;  // the predicted values, turned into the innovations
    for (Eigen::Index j = 0; j < nu.size(); ++j) nu(j) = sat.codes[static_cast<std::size_t>(j)].pseudorange_m - nu(j);
    for (const Eigen::Index j : b.block.cols) nu -= b.block.h.col(j) * (x_(j) - x0(j));
    const int codes = static_cast<int>(nu.size());
    if (update_block(b.block, nu, b.c)) {
      rep.pseudoranges_used += codes;
    } else {
      rep.pseudoranges_rejected += codes;
    }
  }
  apply_rates(epoch.rates, false, rep);
  mirror_lower();
  check_rejections(rep);
  return rep;
}

}  // namespace wns::nav

#include "wns/dds/convert.hpp"

#include "wns/nav/geodesy.hpp"

#include <array>
#include <cmath>

namespace wns::dds {
namespace {

/// The WNS state's motion and clock, which NavPose (from the solution) and
/// FusionCheckpoint (from the filter's nominal state) carry alike.
template <class Msg, class State>
void put_motion(Msg& m, const State& x) {
  m.moved_north_m(x.d_ne_m.x());
  m.moved_east_m(x.d_ne_m.y());
  m.velocity_north_mps(x.v_ne_mps.x());
  m.velocity_east_mps(x.v_ne_mps.y());
  m.heading_rad(x.heading_rad);
  m.step_length_m(x.step_length_m);
  m.gyro_bias_radps(x.gyro_bias_radps);
  m.clock_bias_m(x.clock_bias_m);
  m.clock_drift_mps(x.clock_drift_mps);
}

/// A wearer's running counts, which FusionStatus and FusionCheckpoint carry alike.
template <class Msg>
void put_counters(Msg& m, const fusion::Status& s) {
  m.steps(s.steps);
  m.epochs(s.epochs);
  m.measurements_used(s.measurements_used);
  m.measurements_rejected(s.measurements_rejected);
  m.steps_rejected(s.steps_rejected);
  m.epochs_rejected(s.epochs_rejected);
}

}  // namespace

msg::StepEvent to_msg(const std::string& device_id, int gps_week, const nav::StepEvent& s) {
  msg::StepEvent m;
  m.device_id(device_id);
  m.gps_week(static_cast<std::uint16_t>(gps_week));
  m.t_s(s.t_s);
  m.index(s.index);
  m.frequency_hz(s.frequency_hz);
  m.length_m(s.length_m);
  m.heading_increment_rad(s.heading_increment_rad);
  m.duration_s(s.duration_s);
  m.quality(s.quality);
  m.length_sigma_m(s.length_sigma_m);
  m.length_bias_sigma_m(s.length_bias_sigma_m);
  m.heading_increment_sigma_rad(s.heading_increment_sigma_rad);
  return m;
}

msg::GnssEpoch to_msg(const std::string& device_id, int gps_week, std::uint64_t number, const nav::GnssEpoch& e) {
  msg::GnssEpoch m;
  m.device_id(device_id);
  m.gps_week(static_cast<std::uint16_t>(gps_week));
  m.t_s(e.t_s);
  m.epoch_number(number);
  for (const nav::SatelliteMeasurement& s : e.satellites) {
    msg::SatelliteObservation o;
    o.system(s.system);
    o.prn(static_cast<std::uint16_t>(s.prn));
    o.pseudorange_m(s.pseudorange_m);
    o.has_doppler(s.has_doppler);
    o.pseudorange_rate_mps(s.pseudorange_rate_mps);
    o.cn0_dbhz(s.cn0_dbhz);
    o.sat_position_ecef_m({s.r_sat_ecef_m.x(), s.r_sat_ecef_m.y(), s.r_sat_ecef_m.z()});
    o.sat_velocity_ecef_mps({s.v_sat_ecef_mps.x(), s.v_sat_ecef_mps.y(), s.v_sat_ecef_mps.z()});
    o.sat_clock_m(s.sat_clock_m);
    o.elevation_rad(s.elevation_rad);
    o.atmosphere_delay_m(s.extra_delay_m);
    m.satellites().push_back(o);
  }
  m.phase_t_before_s(e.phase.t_before_s);
  for (const nav::PhaseDifference& d : e.phase.satellites) {
    msg::PhaseDifferenceObservation o;
    o.system(d.system);
    o.prn(static_cast<std::uint16_t>(d.prn));
    o.delta_m(d.delta_m);
    o.sat_position_ecef_m({d.r_sat_ecef_m.x(), d.r_sat_ecef_m.y(), d.r_sat_ecef_m.z()});
    o.sat_position_before_ecef_m({d.r_sat_before_ecef_m.x(), d.r_sat_before_ecef_m.y(), d.r_sat_before_ecef_m.z()});
    o.sat_clock_m(d.sat_clock_m);
    o.sat_clock_before_m(d.sat_clock_before_m);
    o.delay_change_m(d.delay_change_m);
    o.elevation_rad(d.elevation_rad);
    o.noise_factor(d.noise_factor);
    m.phase_differences().push_back(o);
  }
  return m;
}

msg::NavMode to_msg(fusion::Mode mode) {
  switch (mode) {
    case fusion::Mode::kInitializing: return msg::NAV_INITIALIZING;
    case fusion::Mode::kTightlyCoupled: return msg::NAV_TIGHTLY_COUPLED;
    default: return msg::NAV_DEAD_RECKONING;
  }
}

msg::NavPose to_msg(int gps_week, const fusion::Pose& p) {
  const nav::NavSolution& s = p.solution;
  msg::NavPose m;
  m.device_id(p.device_id);
  m.gps_week(static_cast<std::uint16_t>(gps_week));
  m.t_s(s.t_s);
  m.step_index(p.step_index);
  m.latitude_deg(s.position.lat_rad * nav::kRadToDeg);
  m.longitude_deg(s.position.lon_rad * nav::kRadToDeg);
  m.height_m(s.position.height_m);
  put_motion(m, s);
  m.position_covariance_m2({s.covariance(nav::kDn, nav::kDn), s.covariance(nav::kDn, nav::kDe),
                            s.covariance(nav::kDe, nav::kDn), s.covariance(nav::kDe, nav::kDe)});
  m.heading_sigma_rad(std::sqrt(s.covariance(nav::kPsi, nav::kPsi)));
  m.satellites_used(static_cast<std::uint16_t>(p.satellites_used));
  m.satellites_rejected(static_cast<std::uint16_t>(p.satellites_rejected));
  m.mode(to_msg(p.mode));
  m.horizontal_protection_level_m(s.protection_level_m);
  return m;
}

msg::FusionStatus to_msg(const fusion::Status& s) {
  msg::FusionStatus m;
  m.device_id(s.device_id);
  m.t_s(s.t_s);
  m.mode(to_msg(s.mode));
  put_counters(m, s);
  m.nis_mean_per_dof(s.nis_mean_per_dof);
  m.last_gnss_t_s(s.last_gnss_t_s.value_or(-1.0));  // the IDL's "< 0: none"
  m.gnss_gap_s(s.gnss_gap_s);
  m.last_warning(s.last_warning.substr(0, 255));
  return m;
}

std::string from_msg(const msg::StepEvent& m, nav::StepEvent& out) {
  if (!std::isfinite(m.t_s())) return "t_s is not finite";
  if (!(m.frequency_hz() > 0.0) || !std::isfinite(m.frequency_hz())) return "frequency_hz must be finite and > 0";
  if (!(m.length_m() > 0.0) || !std::isfinite(m.length_m())) return "length_m must be finite and > 0";
  if (!std::isfinite(m.heading_increment_rad())) return "heading_increment_rad is not finite";
  if (!(m.duration_s() > 0.0) || !std::isfinite(m.duration_s())) return "duration_s must be finite and > 0";
  out.t_s = m.t_s();
  out.index = m.index();
  out.frequency_hz = m.frequency_hz();
  out.length_m = m.length_m();
  out.heading_increment_rad = m.heading_increment_rad();
  out.duration_s = m.duration_s();
  out.quality = m.quality();
  for (const double v : {m.length_sigma_m(), m.length_bias_sigma_m(), m.heading_increment_sigma_rad()}) {
    if (!(v >= 0.0) || !std::isfinite(v))
      return "length_sigma_m, length_bias_sigma_m and heading_increment_sigma_rad must be finite and >= 0";
  }
  out.length_sigma_m = m.length_sigma_m();
  out.length_bias_sigma_m = m.length_bias_sigma_m();
  out.heading_increment_sigma_rad = m.heading_increment_sigma_rad();
  return "";
}

namespace {

nav::Vec3 vec3(const std::array<double, 3>& a) { return nav::Vec3(a[0], a[1], a[2]); }

std::string phase_from_msg(const msg::GnssEpoch& m, nav::PhaseDifferences& out) {
  out = nav::PhaseDifferences{};
  if (m.phase_differences().empty()) return "";
  if (!std::isfinite(m.phase_t_before_s()) || !(m.phase_t_before_s() < m.t_s()))
    return "phase_t_before_s must be finite and before t_s";
  out.t_before_s = m.phase_t_before_s();
  for (std::size_t i = 0; i < m.phase_differences().size(); ++i) {
    const msg::PhaseDifferenceObservation& o = m.phase_differences()[i];
    const std::string where = "phase_differences[" + std::to_string(i) + "] ";
    nav::PhaseDifference d;
    d.system = o.system();
    d.prn = o.prn();
    d.delta_m = o.delta_m();
    d.r_sat_ecef_m = vec3(o.sat_position_ecef_m());
    d.r_sat_before_ecef_m = vec3(o.sat_position_before_ecef_m());
    if (!d.r_sat_ecef_m.allFinite() || !d.r_sat_before_ecef_m.allFinite() || d.r_sat_ecef_m.norm() < 1.0e7 ||
        d.r_sat_before_ecef_m.norm() < 1.0e7)
      return where + "sat_position_ecef_m or sat_position_before_ecef_m is not a satellite position";
    d.sat_clock_m = o.sat_clock_m();
    d.sat_clock_before_m = o.sat_clock_before_m();
    d.delay_change_m = o.delay_change_m();
    d.elevation_rad = o.elevation_rad();
    d.noise_factor = o.noise_factor();
    for (const double v : {d.delta_m, d.sat_clock_m, d.sat_clock_before_m, d.delay_change_m, d.elevation_rad}) {
      if (!std::isfinite(v)) return where + "a non-finite phase, clock, delay or elevation";
    }
    if (!(d.noise_factor > 0.0) || !std::isfinite(d.noise_factor)) return where + "noise_factor must be finite and > 0";
    out.satellites.push_back(d);
  }
  return "";
}

}  // namespace

std::string from_msg(const msg::GnssEpoch& m, nav::GnssEpoch& out) {
  if (!std::isfinite(m.t_s())) return "t_s is not finite";
  out.t_s = m.t_s();
  out.satellites.clear();
  for (std::size_t i = 0; i < m.satellites().size(); ++i) {
    const msg::SatelliteObservation& o = m.satellites()[i];
    const std::string where = "satellites[" + std::to_string(i) + "] ";
    nav::SatelliteMeasurement s;
    s.system = o.system();
    s.prn = o.prn();
    s.pseudorange_m = o.pseudorange_m();
    if (!std::isfinite(s.pseudorange_m) || s.pseudorange_m <= 0.0)
      return where + "pseudorange_m must be finite and > 0";
    s.has_doppler = o.has_doppler();
    s.pseudorange_rate_mps = o.pseudorange_rate_mps();
    if (s.has_doppler && !std::isfinite(s.pseudorange_rate_mps)) return where + "pseudorange_rate_mps is not finite";
    s.cn0_dbhz = o.cn0_dbhz();
    s.r_sat_ecef_m = nav::Vec3(o.sat_position_ecef_m()[0], o.sat_position_ecef_m()[1], o.sat_position_ecef_m()[2]);
    if (!s.r_sat_ecef_m.allFinite() || s.r_sat_ecef_m.norm() < 1.0e7)
      return where + "sat_position_ecef_m is not a satellite position";
    s.v_sat_ecef_mps =
        nav::Vec3(o.sat_velocity_ecef_mps()[0], o.sat_velocity_ecef_mps()[1], o.sat_velocity_ecef_mps()[2]);
    s.sat_clock_m = o.sat_clock_m();
    s.elevation_rad = o.elevation_rad();
    s.extra_delay_m = o.atmosphere_delay_m();
    if (!std::isfinite(s.sat_clock_m) || !std::isfinite(s.extra_delay_m)) return where + "clock or delay is not finite";
    out.satellites.push_back(s);
  }
  return phase_from_msg(m, out.phase);
}

namespace {

// The IDL carries matrices row major.
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorMap = Eigen::Map<RowMajor>;
using ConstRowMajorMap = Eigen::Map<const RowMajor>;

std::vector<double> row_major(const Eigen::MatrixXd& a) {
  std::vector<double> out(static_cast<std::size_t>(a.size()));
  RowMajorMap(out.data(), a.rows(), a.cols()) = a;
  return out;
}

}  // namespace

bool to_msg(const std::string& instance_id, int gps_week, const fusion::Checkpoint& c, msg::FusionCheckpoint& m,
            std::string* problem) {
  const nav::FilterSnapshot& f = c.filter;
  const std::size_t k = f.multipath_keys.size();
  if (k > 64) {
    *problem = std::to_string(k) + " multipath states, more than the 64 a checkpoint carries";
    return false;
  }
  m.device_id(c.device_id);
  m.instance_id(instance_id);
  m.gps_week(static_cast<std::uint16_t>(gps_week));
  m.step_index(c.step_index);
  m.origin_latitude_rad(f.origin.lat_rad);
  m.origin_longitude_rad(f.origin.lon_rad);
  m.origin_height_m(f.origin.height_m);
  const nav::WnsNominal& x = f.nominal;
  m.t_s(x.t_s);
  put_motion(m, x);
  m.step_length_correction_m(x.step_length_correction_m);
  m.step_frequency_hz(x.step_frequency_hz);
  m.step_duration_s(x.step_duration_s);
  RowMajorMap(m.covariance().data(), nav::kStateSize, nav::kStateSize) = f.covariance;
  m.multipath_keys().assign(f.multipath_keys.begin(), f.multipath_keys.end());
  m.multipath_m().assign(f.multipath_m.data(), f.multipath_m.data() + f.multipath_m.size());
  m.multipath_cross() = row_major(f.multipath_cross);
  m.multipath_cov() = row_major(f.multipath_cov);
  put_counters(m, c.counters);
  m.last_applied_epoch_t_s(c.last_applied_epoch_t_s.value_or(-1.0));  // the IDL's "< 0: none"
  m.latest_t_s(c.latest_t_s);
  m.last_used(static_cast<std::uint16_t>(c.last_used));
  m.last_rejected(static_cast<std::uint16_t>(c.last_rejected));
  m.clone_t_s(f.clone_t_s);
  m.pending_clone_t_s(f.pending_clone_t_s);
  m.pending_clone_lever_s(f.pending_clone_lever_s);
  return true;
}

std::string from_msg(const msg::FusionCheckpoint& m, fusion::Checkpoint& c) {
  const std::size_t k = m.multipath_keys().size();
  if (m.multipath_m().size() != k || m.multipath_cross().size() != (k > 0 ? nav::kStateSize * k : 0) ||
      m.multipath_cov().size() != k * k) {
    return "multipath_m, multipath_cross or multipath_cov does not fit " + std::to_string(k) + " multipath_keys";
  }
  c = fusion::Checkpoint{};
  c.device_id = m.device_id().to_string();
  c.step_index = m.step_index();
  nav::FilterSnapshot& f = c.filter;
  f.origin = nav::Geodetic{m.origin_latitude_rad(), m.origin_longitude_rad(), m.origin_height_m()};
  nav::WnsNominal& x = f.nominal;
  x.t_s = m.t_s();
  x.d_ne_m = nav::Vec2(m.moved_north_m(), m.moved_east_m());
  x.v_ne_mps = nav::Vec2(m.velocity_north_mps(), m.velocity_east_mps());
  x.heading_rad = m.heading_rad();
  x.step_length_correction_m = m.step_length_correction_m();
  x.gyro_bias_radps = m.gyro_bias_radps();
  x.clock_bias_m = m.clock_bias_m();
  x.clock_drift_mps = m.clock_drift_mps();
  x.step_length_m = m.step_length_m();
  x.step_frequency_hz = m.step_frequency_hz();
  x.step_duration_s = m.step_duration_s();
  f.covariance = ConstRowMajorMap(m.covariance().data(), nav::kStateSize, nav::kStateSize);
  const auto kk = static_cast<Eigen::Index>(k);
  f.multipath_keys.assign(m.multipath_keys().begin(), m.multipath_keys().end());
  f.multipath_m = Eigen::Map<const Eigen::VectorXd>(m.multipath_m().data(), kk);
  f.multipath_cross = ConstRowMajorMap(m.multipath_cross().data(), kk > 0 ? nav::kStateSize : 0, kk);
  f.multipath_cov = ConstRowMajorMap(m.multipath_cov().data(), kk, kk);
  f.clone_t_s = m.clone_t_s();
  f.pending_clone_t_s = m.pending_clone_t_s();
  f.pending_clone_lever_s = m.pending_clone_lever_s();
  c.counters.steps = m.steps();
  c.counters.epochs = m.epochs();
  c.counters.measurements_used = m.measurements_used();
  c.counters.measurements_rejected = m.measurements_rejected();
  c.counters.steps_rejected = m.steps_rejected();
  c.counters.epochs_rejected = m.epochs_rejected();
  // The IDL's "< 0: none"; a NaN is kept, for validate() to refuse.
  if (!(m.last_applied_epoch_t_s() < 0.0)) c.last_applied_epoch_t_s = m.last_applied_epoch_t_s();
  c.latest_t_s = m.latest_t_s();
  c.last_used = m.last_used();
  c.last_rejected = m.last_rejected();
  const std::vector<std::string> errors = fusion::validate(c);
  if (!errors.empty()) return errors.front();
  return "";
}

}  // namespace wns::dds

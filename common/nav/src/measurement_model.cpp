#include "wns/nav/measurement_model.hpp"

namespace wns::nav {

EpochPoint epoch_point(const LocalFrame& frame, const WnsNominal& x, double dt_move_s, double dt_clock_s) {
  EpochPoint p;
  // Position carried to the epoch with the velocity states: D(t) = D_k + V_k (t - t_k).
  p.d_ne_m = x.d_ne_m + x.v_ne_mps * dt_move_s;
  p.r_ecef_m = frame.ecef_from_moved(p.d_ne_m);
  p.dr_dd = frame.d_ecef_d_moved(p.d_ne_m);
  p.v_ecef_mps = p.dr_dd * x.v_ne_mps;
  p.clock_bias_m = x.clock_bias_m + x.clock_drift_mps * dt_clock_s;
  p.dt_move_s = dt_move_s;
  p.dt_clock_s = dt_clock_s;
  return p;
}

LinearizedMeasurement pseudorange_measurement(const EpochPoint& p, const SatelliteMeasurement& sat) {
  LinearizedMeasurement m;
  m.geometry = range_geometry(sat.r_sat_ecef_m, p.r_ecef_m);
  m.predicted = predicted_pseudorange_m(m.geometry, p.clock_bias_m, sat.sat_clock_m, sat.extra_delay_m);
  // (21)-(23) chain rule, e_i the unit line of sight from the satellite to the user.
  const Eigen::RowVector2d e_d = m.geometry.los_sat_to_user.transpose() * p.dr_dd;
  m.h.segment<2>(kDn) = e_d;
  m.h.segment<2>(kVn) = e_d * p.dt_move_s;
  m.h(kCb) = 1.0;
  m.h(kCd) = p.dt_clock_s;
  return m;
}

LinearizedMeasurement pseudorange_rate_measurement(const EpochPoint& p, const WnsNominal& x,
                                                   const SatelliteMeasurement& sat) {
  LinearizedMeasurement m;
  m.geometry = range_geometry(sat.r_sat_ecef_m, p.r_ecef_m);
  m.predicted = predicted_pseudorange_rate_mps(m.geometry, sat.v_sat_ecef_mps, p.v_ecef_mps, x.clock_drift_mps);
  m.h.segment<2>(kVn) = m.geometry.los_sat_to_user.transpose() * p.dr_dd;
  m.h(kCd) = 1.0;
  return m;
}

ClonePoint clone_point(const LocalFrame& frame, const Vec2& clone_d_ne_m) {
  return ClonePoint{frame.ecef_from_moved(clone_d_ne_m), frame.d_ecef_d_moved(clone_d_ne_m)};
}

PhaseDifferenceRow phase_difference_measurement(const LocalFrame& frame, const EpochPoint& now,
                                                const Vec2& clone_d_ne_m, const PhaseDifference& d) {
  return phase_difference_measurement(now, clone_point(frame, clone_d_ne_m), d);
}

PhaseDifferenceRow phase_difference_measurement(const EpochPoint& now, const ClonePoint& clone,
                                                const PhaseDifference& d) {
  PhaseDifferenceRow row;
  const RangeGeometry g_now = range_geometry(d.r_sat_ecef_m, now.r_ecef_m);
  const RangeGeometry g_before = range_geometry(d.r_sat_before_ecef_m, clone.r_ecef_m);
  // (P1) without the receiver clock's change.
  row.predicted = g_now.range_m - g_before.range_m - (d.sat_clock_m - d.sat_clock_before_m) + d.delay_change_m;
  const Eigen::RowVector2d e_d = g_now.los_sat_to_user.transpose() * now.dr_dd;
  row.h.segment<2>(kDn) = e_d;
  row.h.segment<2>(kVn) = e_d * now.dt_move_s;
  row.h_clone = -g_before.los_sat_to_user.transpose() * clone.dr_dc;
  row.los_sat_to_user_ecef = g_now.los_sat_to_user;
  return row;
}

}  // namespace wns::nav

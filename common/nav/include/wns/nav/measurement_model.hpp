// Linearized GNSS measurements of the error state (model.md eq. 21-29).
#pragma once

#include "wns/nav/geodesy.hpp"
#include "wns/nav/mechanization.hpp"
#include "wns/nav/range_model.hpp"
#include "wns/nav/types.hpp"

namespace wns::nav {

using RowH = Eigen::Matrix<double, 1, kStateSize>;

/// Where the receiver is at the epoch: the nominal carried from its state
/// time by dt_move with its velocity, and its clock by dt_clock with its drift.
struct EpochPoint {
  Vec2 d_ne_m = Vec2::Zero();
  Vec3 r_ecef_m = Vec3::Zero();
  Vec3 v_ecef_mps = Vec3::Zero();
  Eigen::Matrix<double, 3, 2> dr_dd = Eigen::Matrix<double, 3, 2>::Zero();
  double clock_bias_m = 0.0;
  double dt_move_s = 0.0;
  double dt_clock_s = 0.0;
};
EpochPoint epoch_point(const LocalFrame& frame, const WnsNominal& x, double dt_move_s, double dt_clock_s);

struct LinearizedMeasurement {
  double predicted = 0.0;  ///< m or m/s
  RowH h = RowH::Zero();
  RangeGeometry geometry;
};

/// (19), (28): rho = |r_sat - r_u(P0, D + V dt)| + cb + cd dt;
/// H = [e.dr/dD_N, e.dr/dD_E, dt e.dr/dD_N, dt e.dr/dD_E, 0, 0, 0, 1, dt].
LinearizedMeasurement pseudorange_measurement(const EpochPoint& p, const SatelliteMeasurement& sat);

/// Pseudorange rate: rho' = -u.(v_sat - v_u) + cd; H = [0, 0, e.dr/dD_N, e.dr/dD_E, 0, 0, 0, 0, 1].
LinearizedMeasurement pseudorange_rate_measurement(const EpochPoint& p, const WnsNominal& x,
                                                   const SatelliteMeasurement& sat);

/// (P1) One satellite's carrier phase differenced between the epoch before
/// (the receiver at the clone c of the moved distance then) and now:
///   dphi = |r_sat(t) - r_u(P0, D + V dt)| - |r_sat(t0) - r_u(P0, c)| - [c dt_sv(t) - c dt_sv(t0)]
///          + delay change + c [dt_u(t) - dt_u(t0)] + eps,
/// predicted without the receiver clock's change (filter_phase.cpp differences it away);
/// h: [e.dr/dD_N, e.dr/dD_E, dt e.dr/dD_N, dt e.dr/dD_E, 0, ...] at now, h_clone: -e0.dr/dc at the clone.
struct PhaseDifferenceRow {
  double predicted = 0.0;
  RowH h = RowH::Zero();
  Eigen::RowVector2d h_clone = Eigen::RowVector2d::Zero();
  Vec3 los_sat_to_user_ecef = Vec3::Zero();  ///< now
};
/// The clone's point: its moved distance in ECEF and dr/dc, the same for every row of an epoch.
struct ClonePoint {
  Vec3 r_ecef_m = Vec3::Zero();
  Eigen::Matrix<double, 3, 2> dr_dc = Eigen::Matrix<double, 3, 2>::Zero();
};
ClonePoint clone_point(const LocalFrame& frame, const Vec2& clone_d_ne_m);
PhaseDifferenceRow phase_difference_measurement(const EpochPoint& now, const ClonePoint& clone,
                                                const PhaseDifference& d);
PhaseDifferenceRow phase_difference_measurement(const LocalFrame& frame, const EpochPoint& now,
                                                const Vec2& clone_d_ne_m, const PhaseDifference& d);

}  // namespace wns::nav

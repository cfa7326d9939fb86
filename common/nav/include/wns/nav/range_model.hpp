// Pseudorange and pseudorange-rate model (model.md eq. 19, 21-28).
#pragma once

#include "wns/nav/constants.hpp"
#include "wns/nav/state_index.hpp"

namespace wns::nav {

/// The geometric part of one satellite's range at the receiver.
struct RangeGeometry {
  double range_m = 0.0;                      ///< |R_z(we tau) r_sat - r_u|, Sagnac included
  Vec3 los_sat_to_user = Vec3::Zero();       ///< e_i = (r_u - r_sat_rot) / range: unit line of sight, satellite to user
  Vec3 r_sat_rotated_ecef_m = Vec3::Zero();  ///< satellite position in the ECEF frame of the reception time
};

/// Range from the satellite position at transmission time (ECEF of the
/// transmission epoch) to the receiver at reception time: the satellite
/// position is rotated about the z axis by the Earth's rotation during the
/// time of flight tau = range / c (Sagnac effect; IS-GPS-200 20.3.3.4.3.4).
RangeGeometry range_geometry(const Vec3& r_sat_ecef_m, const Vec3& r_user_ecef_m);

/// (19) Predicted pseudorange: range + receiver clock bias - satellite clock
/// correction + modelled delays, all in metres.
double predicted_pseudorange_m(const RangeGeometry& g, double clock_bias_m, double sat_clock_m, double extra_delay_m);

/// Predicted pseudorange rate: the rate of change of the range seen from a
/// receiver moving at v_user (ECEF), plus the receiver clock drift, minus the
/// satellite clock drift.
double predicted_pseudorange_rate_mps(const RangeGeometry& g, const Vec3& v_sat_ecef_mps, const Vec3& v_user_ecef_mps,
                                      double clock_drift_mps, double sat_clock_drift_mps = 0.0);

/// Elevation of the satellite seen from the user, rad.
double elevation_rad(const Vec3& r_sat_ecef_m, const Vec3& r_user_ecef_m);

}  // namespace wns::nav

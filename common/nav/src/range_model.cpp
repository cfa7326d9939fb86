#include "wns/nav/range_model.hpp"

#include "wns/nav/geodesy.hpp"

#include <cmath>

namespace wns::nav {

namespace {
Vec3 rotate_earth(const Vec3& r, double tau_s) {
  const double theta = kEarthRotation_radps * tau_s;
  // Below 1e-3 rad (any satellite: tau < 0.14 s gives 1e-5) the series is cos and sin to double
  // precision (the first term left out is below 2e-21), without the library's argument reduction.
  const double t2 = theta * theta;
  const bool small = std::abs(theta) < 1e-3;
  const double c = small ? 1.0 - t2 / 2.0 + t2 * t2 / 24.0 : std::cos(theta);
  const double s = small ? theta * (1.0 - t2 / 6.0 + t2 * t2 / 120.0) : std::sin(theta);
  return Vec3(c * r.x() + s * r.y(), -s * r.x() + c * r.y(), r.z());
}
}  // namespace

RangeGeometry range_geometry(const Vec3& r_sat_ecef_m, const Vec3& r_user_ecef_m) {
  RangeGeometry g;
  double range = (r_sat_ecef_m - r_user_ecef_m).norm();
  // Two fixed-point iterations on tau converge far below a millimetre (tau ~ 70 ms, we*tau ~ 5e-6 rad).
  for (int i = 0; i < 2; ++i) {
    g.r_sat_rotated_ecef_m = rotate_earth(r_sat_ecef_m, range / kSpeedOfLight_mps);
    range = (g.r_sat_rotated_ecef_m - r_user_ecef_m).norm();
  }
  g.range_m = range;
  g.los_sat_to_user = (r_user_ecef_m - g.r_sat_rotated_ecef_m) / range;
  return g;
}

double predicted_pseudorange_m(const RangeGeometry& g, double clock_bias_m, double sat_clock_m, double extra_delay_m) {
  return g.range_m + clock_bias_m - sat_clock_m + extra_delay_m;
}

double predicted_pseudorange_rate_mps(const RangeGeometry& g, const Vec3& v_sat_ecef_mps, const Vec3& v_user_ecef_mps,
                                      double clock_drift_mps, double sat_clock_drift_mps) {
  // d|r_sat - r_u|/dt = u . (v_sat - v_u), u = (r_sat - r_u)/|.| = -e.
  return -g.los_sat_to_user.dot(v_sat_ecef_mps - v_user_ecef_mps) + clock_drift_mps - sat_clock_drift_mps;
}

double elevation_rad(const Vec3& r_sat_ecef_m, const Vec3& r_user_ecef_m) {
  const Geodetic g = geodetic_from_ecef(r_user_ecef_m);
  const Vec3 u = (r_sat_ecef_m - r_user_ecef_m).normalized();
  return std::asin(-u.dot(down_unit_ecef(g.lat_rad, g.lon_rad)));
}

}  // namespace wns::nav

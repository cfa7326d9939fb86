// WGS-84 geodesy for the WNS: geodetic <-> ECEF and the moved distance D
// (north, east) from the start point P0 to latitude, longitude and height
// (model.md eq. 20 and 24, with the ellipsoid's meridian and prime-vertical
// radii at P0 instead of the paper's mean spherical radius).
#pragma once

#include "wns/nav/state_index.hpp"

namespace wns::nav {

/// A geodetic position: WGS-84 latitude and longitude in radians, ellipsoidal height in m.
struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double height_m = 0.0;
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;

Vec3 ecef_from_geodetic(const Geodetic& g);
Geodetic geodetic_from_ecef(const Vec3& r_ecef_m);

/// Meridian radius of curvature M(lat), m.
double meridian_radius_m(double lat_rad);
/// Prime-vertical radius of curvature N(lat), m.
double prime_vertical_radius_m(double lat_rad);

/// Unit vectors of the local north and east directions at (lat, lon), in ECEF (eq. 25, 26).
Vec3 north_unit_ecef(double lat_rad, double lon_rad);
Vec3 east_unit_ecef(double lat_rad, double lon_rad);
Vec3 down_unit_ecef(double lat_rad, double lon_rad);
/// Unit vector in ECEF toward azimuth az (from north toward east) and elevation el seen from g.
Vec3 direction_ecef(const Geodetic& g, double azimuth_rad, double elevation_rad);

/// The local frame at the start point P0: converts the moved distance D to
/// geodetic and ECEF positions at the height of P0 (the paper's level ground).
class LocalFrame {
 public:
  explicit LocalFrame(const Geodetic& p0);

  const Geodetic& origin() const { return p0_; }
  const Vec3& origin_ecef_m() const { return r0_ecef_m_; }

  /// (20), (24): L = L0 + D_N / (M0 + h0), l = l0 + D_E / ((N0 + h0) cos L0), h = h0 + height_offset.
  Geodetic geodetic_from_moved(const Vec2& d_ne_m, double height_offset_m = 0.0) const;
  Vec2 moved_from_geodetic(const Geodetic& g) const;
  Vec3 ecef_from_moved(const Vec2& d_ne_m, double height_offset_m = 0.0) const;

  /// d r_ecef / d D (3x2): columns d/dD_N and d/dD_E, exact for the mapping above.
  Eigen::Matrix<double, 3, 2> d_ecef_d_moved(const Vec2& d_ne_m) const;

  /// Rotation from ECEF to local NED at geodetic position g.
  static Eigen::Matrix3d ned_from_ecef_rotation(const Geodetic& g);

 private:
  Geodetic p0_;
  Vec3 r0_ecef_m_;
  double rm0_m_;  ///< M0 + h0
  double rn0_m_;  ///< (N0 + h0) cos L0
};

}  // namespace wns::nav

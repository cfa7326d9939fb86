#include "wns/nav/geodesy.hpp"

#include <GeographicLib/Ellipsoid.hpp>
#include <GeographicLib/Geocentric.hpp>

#include <cmath>

namespace wns::nav {

Vec3 ecef_from_geodetic(const Geodetic& g) {
  Vec3 r;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.height_m, r.x(), r.y(),
                                             r.z());
  return r;
}

Geodetic geodetic_from_ecef(const Vec3& r_ecef_m) {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double h_m = 0.0;
  GeographicLib::Geocentric::WGS84().Reverse(r_ecef_m.x(), r_ecef_m.y(), r_ecef_m.z(), lat_deg, lon_deg, h_m);
  return Geodetic{lat_deg * kDegToRad, lon_deg * kDegToRad, h_m};
}

double meridian_radius_m(double lat_rad) {
  return GeographicLib::Ellipsoid::WGS84().MeridionalCurvatureRadius(lat_rad * kRadToDeg);
}

double prime_vertical_radius_m(double lat_rad) {
  return GeographicLib::Ellipsoid::WGS84().TransverseCurvatureRadius(lat_rad * kRadToDeg);
}

Vec3 north_unit_ecef(double lat_rad, double lon_rad) {
  return Vec3(-std::sin(lat_rad) * std::cos(lon_rad), -std::sin(lat_rad) * std::sin(lon_rad), std::cos(lat_rad));
}

Vec3 east_unit_ecef(double /*lat_rad*/, double lon_rad) { return Vec3(-std::sin(lon_rad), std::cos(lon_rad), 0.0); }

Vec3 down_unit_ecef(double lat_rad, double lon_rad) {
  return Vec3(-std::cos(lat_rad) * std::cos(lon_rad), -std::cos(lat_rad) * std::sin(lon_rad), -std::sin(lat_rad));
}

Vec3 direction_ecef(const Geodetic& g, double azimuth_rad, double elevation_rad) {
  return north_unit_ecef(g.lat_rad, g.lon_rad) * (std::cos(elevation_rad) * std::cos(azimuth_rad)) +
         east_unit_ecef(g.lat_rad, g.lon_rad) * (std::cos(elevation_rad) * std::sin(azimuth_rad)) -
         down_unit_ecef(g.lat_rad, g.lon_rad) * std::sin(elevation_rad);
}

LocalFrame::LocalFrame(const Geodetic& p0)
    : p0_(p0),
      r0_ecef_m_(ecef_from_geodetic(p0)),
      rm0_m_(meridian_radius_m(p0.lat_rad) + p0.height_m),
      rn0_m_((prime_vertical_radius_m(p0.lat_rad) + p0.height_m) * std::cos(p0.lat_rad)) {}

Geodetic LocalFrame::geodetic_from_moved(const Vec2& d_ne_m, double height_offset_m) const {
  return Geodetic{p0_.lat_rad + d_ne_m.x() / rm0_m_, p0_.lon_rad + d_ne_m.y() / rn0_m_, p0_.height_m + height_offset_m};
}

Vec2 LocalFrame::moved_from_geodetic(const Geodetic& g) const {
  return Vec2((g.lat_rad - p0_.lat_rad) * rm0_m_, (g.lon_rad - p0_.lon_rad) * rn0_m_);
}

Vec3 LocalFrame::ecef_from_moved(const Vec2& d_ne_m, double height_offset_m) const {
  return ecef_from_geodetic(geodetic_from_moved(d_ne_m, height_offset_m));
}

Eigen::Matrix<double, 3, 2> LocalFrame::d_ecef_d_moved(const Vec2& d_ne_m) const {
  // r = ecef(L, l, h): dr/dL = (M + h) n, dr/dl = (N + h) cos L e; with
  // dL/dD_N = 1 / (M0 + h0) and dl/dD_E = 1 / ((N0 + h0) cos L0).
  const Geodetic g = geodetic_from_moved(d_ne_m);
  Eigen::Matrix<double, 3, 2> j;
  j.col(0) = north_unit_ecef(g.lat_rad, g.lon_rad) * ((meridian_radius_m(g.lat_rad) + g.height_m) / rm0_m_);
  j.col(1) = east_unit_ecef(g.lat_rad, g.lon_rad) *
             ((prime_vertical_radius_m(g.lat_rad) + g.height_m) * std::cos(g.lat_rad) / rn0_m_);
  return j;
}

Eigen::Matrix3d LocalFrame::ned_from_ecef_rotation(const Geodetic& g) {
  Eigen::Matrix3d r;
  r.row(0) = north_unit_ecef(g.lat_rad, g.lon_rad).transpose();
  r.row(1) = east_unit_ecef(g.lat_rad, g.lon_rad).transpose();
  r.row(2) = down_unit_ecef(g.lat_rad, g.lon_rad).transpose();
  return r;
}

}  // namespace wns::nav

// Tracks with known values the export tests share.
#pragma once

#include "wns/export/track.hpp"

#include <cmath>
#include <string>

namespace wns::exports::testing {

// GPS week 2200 starts on Sunday 2022-03-06 00:00:00 GPS time; GPST - UTC
// was 18 s then, so tow 100.5 s is 2022-03-06T00:01:22.500Z.
inline TrackPoint first_point() {
  TrackPoint p;
  p.gps_week = 2200;
  p.tow_s = 100.5;
  p.step_index = 1;
  p.latitude_deg = 36.5;
  p.longitude_deg = 127.25;
  p.height_m = 52.0;
  p.north_m = 0.5;
  p.east_m = 0.25;
  p.velocity_north_mps = 1.2;
  p.velocity_east_mps = 0.5;
  p.heading_rad = 0.25;
  p.step_length_m = 0.7;
  p.cov_nn_m2 = 4.0;
  p.cov_ne_m2 = 0.5;
  p.cov_ee_m2 = 9.0;
  p.heading_sigma_rad = 0.01;
  p.satellites_used = 5;
  p.satellites_rejected = 1;
  p.mode = Mode::kTightlyCoupled;
  return p;
}

// South and west of the equator and Greenwich (the hemisphere letters and
// signs), at rest, dead reckoning.
inline TrackPoint second_point() {
  TrackPoint p;
  p.gps_week = 2200;
  p.tow_s = 101.25;
  p.step_index = 2;
  p.latitude_deg = -33.45;
  p.longitude_deg = -70.666666667;
  p.height_m = 52.125;
  p.north_m = 1.0;
  p.east_m = -0.5;
  p.heading_rad = 1.0;
  p.step_length_m = 0.72;
  p.cov_nn_m2 = 4.41;
  p.cov_ne_m2 = -0.25;
  p.cov_ee_m2 = 6.25;
  p.heading_sigma_rad = 0.02;
  p.satellites_used = 3;
  p.satellites_rejected = 0;
  p.mode = Mode::kDeadReckoning;
  return p;
}

inline Track two_point_track() { return Track{"wearer-7", {first_point(), second_point()}}; }

// A walk of n points: a circle of radius_m around (lat0, lon0), one point
// per 0.5 s from tow0, modes cycling through tightly coupled and dead
// reckoning, the uncertainty growing.
inline Track walk(const std::string& id, int n, double lat0_deg, double lon0_deg, double radius_m, int week,
                  double tow0_s) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kMetresPerDegree = 111320.0;  // near enough for test coordinates
  Track t{id, {}};
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    TrackPoint p;
    p.gps_week = week;
    p.tow_s = tow0_s + 0.5 * i;
    p.step_index = static_cast<std::uint64_t>(i + 1);
    p.latitude_deg = lat0_deg + radius_m * std::cos(a) / kMetresPerDegree;
    p.longitude_deg = lon0_deg + radius_m * std::sin(a) / (kMetresPerDegree * std::cos(lat0_deg * kPi / 180.0));
    p.height_m = 40.0 + 0.01 * i;
    p.velocity_north_mps = -std::sin(a);
    p.velocity_east_mps = std::cos(a);
    p.heading_rad = a + kPi / 2.0;
    p.step_length_m = 0.7;
    p.cov_nn_m2 = 1.0 + 0.1 * i;
    p.cov_ne_m2 = 0.05 * i;
    p.cov_ee_m2 = 2.0 + 0.1 * i;
    p.heading_sigma_rad = 0.01;
    p.satellites_used = static_cast<unsigned>(4 + i % 5);
    p.mode = i % 7 == 6 ? Mode::kDeadReckoning : Mode::kTightlyCoupled;
    t.points.push_back(p);
  }
  return t;
}

}  // namespace wns::exports::testing

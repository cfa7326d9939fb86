#include "wns/export/track.hpp"
#include "wns/nav/time_constants.hpp"

#include <algorithm>
#include <cmath>

namespace wns::exports {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::kInitializing: return "initializing";
    case Mode::kTightlyCoupled: return "tightly_coupled";
    case Mode::kDeadReckoning: return "dead_reckoning";
  }
  return "unknown";
}

double TrackPoint::sigma_north_m() const { return std::sqrt(cov_nn_m2); }
double TrackPoint::sigma_east_m() const { return std::sqrt(cov_ee_m2); }

std::string check_point(const TrackPoint& p) {
  for (const double v : {p.tow_s, p.latitude_deg, p.longitude_deg, p.height_m, p.north_m, p.east_m,
                         p.velocity_north_mps, p.velocity_east_mps, p.heading_rad, p.step_length_m, p.cov_nn_m2,
                         p.cov_ne_m2, p.cov_ee_m2, p.heading_sigma_rad}) {
    if (!std::isfinite(v)) return "a value is not finite";
  }
  if (p.gps_week < 0) return "negative GPS week";
  if (p.tow_s < 0.0 || p.tow_s >= nav::kSecondsPerWeek_s) return "time of week outside [0, 604800) s";
  if (p.latitude_deg < -90.0 || p.latitude_deg > 90.0) return "latitude outside [-90, 90] deg";
  if (p.longitude_deg < -180.0 || p.longitude_deg > 180.0) return "longitude outside [-180, 180] deg";
  // A 2x2 symmetric matrix is positive semi-definite when both diagonal
  // entries and the determinant are >= 0.
  if (p.cov_nn_m2 < 0.0 || p.cov_ee_m2 < 0.0 || p.cov_nn_m2 * p.cov_ee_m2 - p.cov_ne_m2 * p.cov_ne_m2 < 0.0) {
    return "position covariance not positive semi-definite";
  }
  if (p.heading_sigma_rad < 0.0) return "negative heading sigma";
  return "";
}

double gps_seconds(const TrackPoint& p) { return static_cast<double>(p.gps_week) * nav::kSecondsPerWeek_s + p.tow_s; }

ModeCounts count_modes(const Track& t) {
  ModeCounts c;
  for (const TrackPoint& p : t.points) {
    switch (p.mode) {
      case Mode::kInitializing: ++c.initializing; break;
      case Mode::kTightlyCoupled: ++c.tightly_coupled; break;
      case Mode::kDeadReckoning: ++c.dead_reckoning; break;
    }
  }
  return c;
}

void TrackSet::add(const std::string& device_id, const TrackPoint& p) {
  auto it = std::lower_bound(tracks_.begin(), tracks_.end(), device_id,
                             [](const Track& t, const std::string& id) { return t.device_id < id; });
  if (it == tracks_.end() || it->device_id != device_id) it = tracks_.insert(it, Track{device_id, {}});
  it->points.push_back(p);
  ++points_;
}

std::vector<Track> TrackSet::tracks() const {
  std::vector<Track> out = tracks_;
  for (Track& t : out) {
    std::stable_sort(t.points.begin(), t.points.end(),
                     [](const TrackPoint& a, const TrackPoint& b) { return gps_seconds(a) < gps_seconds(b); });
  }
  return out;
}

}  // namespace wns::exports

// The plain data the export writers take: one track per wearer, its points
// in time order, each a fused pose with its horizontal uncertainty.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wns::exports {

/// The fusion's navigation mode of a pose (wns.idl NavMode).
enum class Mode { kInitializing, kTightlyCoupled, kDeadReckoning };
/// "initializing", "tightly_coupled" or "dead_reckoning".
const char* mode_name(Mode m);

struct TrackPoint {
  int gps_week = 0;    ///< continuous GPS week (no 1024 roll-over)
  double tow_s = 0.0;  ///< GPS seconds of week, [0, 604800)
  std::uint64_t step_index = 0;
  double latitude_deg = 0.0;  ///< WGS-84
  double longitude_deg = 0.0;
  double height_m = 0.0;  ///< WGS-84 ellipsoidal height
  double north_m = 0.0;   ///< moved distance from the start point, frame n
  double east_m = 0.0;
  double velocity_north_mps = 0.0;
  double velocity_east_mps = 0.0;
  double heading_rad = 0.0;  ///< from north toward east
  double step_length_m = 0.0;
  double cov_nn_m2 = 0.0;  ///< horizontal position covariance, north-east
  double cov_ne_m2 = 0.0;
  double cov_ee_m2 = 0.0;
  double heading_sigma_rad = 0.0;
  unsigned satellites_used = 0;      ///< in the last GNSS update
  unsigned satellites_rejected = 0;  ///< by the innovation gate in the last update
  Mode mode = Mode::kInitializing;

  double sigma_north_m() const;  ///< sqrt(cov_nn_m2)
  double sigma_east_m() const;   ///< sqrt(cov_ee_m2)
};

struct Track {
  std::string device_id;
  std::vector<TrackPoint> points;  ///< in time order
};

/// "" when the writers can take the point, else what is wrong with it:
/// non-finite values, latitude outside [-90, 90], longitude outside
/// [-180, 180], time of week outside [0, 604800), a negative week or a
/// covariance that is not positive semi-definite.
std::string check_point(const TrackPoint& p);

/// Seconds since the GPS epoch (for ordering points).
double gps_seconds(const TrackPoint& p);

/// Counts of the points in each mode, indexed by Mode.
struct ModeCounts {
  std::uint64_t initializing = 0;
  std::uint64_t tightly_coupled = 0;
  std::uint64_t dead_reckoning = 0;
};
ModeCounts count_modes(const Track& t);

/// Groups points of several wearers into tracks: one per device id, tracks in
/// order of device id, points stably sorted by GPS time within each.
class TrackSet {
 public:
  void add(const std::string& device_id, const TrackPoint& p);
  std::vector<Track> tracks() const;
  std::uint64_t points() const { return points_; }

 private:
  std::vector<Track> tracks_;
  std::uint64_t points_ = 0;
};

}  // namespace wns::exports

// The dashboard's JSON forms of the project's DDS samples: the project
// schema (field names as in idl/wns.idl, the mode as text) and the
// foxglove.LocationFix form of a pose for map views. Pure functions, no I/O.
#pragma once

#include "wnsPubSubTypes.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>

namespace wns::dashboard {

/// "initializing", "tightly_coupled" or "dead_reckoning".
const char* mode_name(wns::msg::NavMode mode);

/// The NavPose's north-east covariance (m^2, row major [NN NE; EN EE]) as the
/// 3x3 ENU covariance of LocationFix (row major, East first). Up is unknown
/// to the filter (level ground): its variance is up_variance_m2, and the up
/// cross terms are zero.
std::array<double, 9> covariance_ne_to_enu(const std::array<double, 4>& ne_m2, double up_variance_m2);

/// LocationFix position_covariance_type: 2 (diagonal known) when the north-east
/// cross term is zero, 3 (known) otherwise.
int covariance_type(const std::array<double, 4>& ne_m2);

/// Seconds and nanoseconds since the Unix epoch in UTC of a GPS week and
/// seconds of week, with the GPS-UTC offset in seconds (18 since 2017).
struct UnixTime {
  std::int64_t sec = 0;
  std::uint32_t nsec = 0;
};
UnixTime gps_to_unix(unsigned gps_week, double t_s, int leap_seconds);

nlohmann::json pose_to_json(const wns::msg::NavPose& pose);
/// foxglove.LocationFix; frame_id is the device id.
nlohmann::json pose_to_location_fix(const wns::msg::NavPose& pose, int leap_seconds, double up_variance_m2);
nlohmann::json status_to_json(const wns::msg::FusionStatus& status);
nlohmann::json step_to_json(const wns::msg::StepEvent& step);
/// The epoch without the satellite states: per satellite its id, C/N0,
/// elevation and whether Doppler came with it.
nlohmann::json gnss_epoch_to_json(const wns::msg::GnssEpoch& epoch);

/// One point of a wearer's track history (Server::add_history): step, time, the
/// moved distance from the start point P0 (north_m, east_m), latitude, longitude and mode.
nlohmann::json pose_history_point(const wns::msg::NavPose& pose);

/// JSON Schema (draft 2020-12 subset) texts for the channels' advertise.
const std::string& pose_schema();
const std::string& location_fix_schema();
const std::string& status_schema();
const std::string& step_schema();
const std::string& gnss_epoch_schema();
/// wns.dashboard.TrackHistory: {device_id, points_seen, stride, points: [pose_history_point...]}.
const std::string& track_history_schema();

}  // namespace wns::dashboard

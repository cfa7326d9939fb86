#include "json_convert.hpp"
#include "wns/nav/time_constants.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace wns::dashboard {

namespace {

using nlohmann::json;

constexpr std::int64_t kGpsEpochUnixS = 315964800;  // 1980-01-06T00:00:00Z

std::array<double, 4> ne_covariance(const wns::msg::NavPose& pose) {
  std::array<double, 4> c{};
  for (std::size_t i = 0; i < 4; ++i) c[i] = pose.position_covariance_m2()[i];
  return c;
}

/// An object schema whose properties are (name, JSON type) pairs.
json object_schema(const std::string& title, std::initializer_list<std::pair<const char*, json>> properties) {
  json props = json::object();
  for (const auto& [name, type] : properties) props[name] = type.is_string() ? json{{"type", type}} : type;
  return json{{"title", title}, {"type", "object"}, {"properties", props}};
}

json number_array(std::size_t n) {
  return json{{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", n}, {"maxItems", n}};
}

json mode_enum() { return json{{"type", "string"}, {"enum", {"initializing", "tightly_coupled", "dead_reckoning"}}}; }

}  // namespace

const char* mode_name(wns::msg::NavMode mode) {
  switch (mode) {
    case wns::msg::NAV_INITIALIZING: return "initializing";
    case wns::msg::NAV_TIGHTLY_COUPLED: return "tightly_coupled";
    case wns::msg::NAV_DEAD_RECKONING: return "dead_reckoning";
  }
  return "unknown";
}

std::array<double, 9> covariance_ne_to_enu(const std::array<double, 4>& ne_m2, double up_variance_m2) {
  // ENU index 0 = East, 1 = North, 2 = Up; NE index 0 = North, 1 = East.
  const double nn = ne_m2[0], ne = ne_m2[1], en = ne_m2[2], ee = ne_m2[3];
  return {ee,  en,  0.0,  //
          ne,  nn,  0.0,  //
          0.0, 0.0, up_variance_m2};
}

int covariance_type(const std::array<double, 4>& ne_m2) { return ne_m2[1] == 0.0 && ne_m2[2] == 0.0 ? 2 : 3; }

UnixTime gps_to_unix(unsigned gps_week, double t_s, int leap_seconds) {
  const double whole = std::floor(t_s);
  auto nsec = static_cast<std::int64_t>(std::llround((t_s - whole) * 1e9));
  std::int64_t sec = kGpsEpochUnixS + static_cast<std::int64_t>(gps_week) * nav::kSecondsPerWeek +
                     static_cast<std::int64_t>(whole) - leap_seconds;
  if (nsec >= 1000000000) {
    nsec -= 1000000000;
    ++sec;
  }
  return {sec, static_cast<std::uint32_t>(nsec)};
}

json pose_to_json(const wns::msg::NavPose& p) {
  return json{{"device_id", p.device_id()},
              {"gps_week", p.gps_week()},
              {"t_s", p.t_s()},
              {"step_index", p.step_index()},
              {"latitude_deg", p.latitude_deg()},
              {"longitude_deg", p.longitude_deg()},
              {"height_m", p.height_m()},
              {"moved_north_m", p.moved_north_m()},
              {"moved_east_m", p.moved_east_m()},
              {"velocity_north_mps", p.velocity_north_mps()},
              {"velocity_east_mps", p.velocity_east_mps()},
              {"heading_rad", p.heading_rad()},
              {"step_length_m", p.step_length_m()},
              {"gyro_bias_radps", p.gyro_bias_radps()},
              {"clock_bias_m", p.clock_bias_m()},
              {"clock_drift_mps", p.clock_drift_mps()},
              {"position_covariance_m2", ne_covariance(p)},
              {"heading_sigma_rad", p.heading_sigma_rad()},
              {"satellites_used", p.satellites_used()},
              {"satellites_rejected", p.satellites_rejected()},
              {"mode", mode_name(p.mode())}};
}

json pose_to_location_fix(const wns::msg::NavPose& p, int leap_seconds, double up_variance_m2) {
  const auto ne = ne_covariance(p);
  const UnixTime t = gps_to_unix(p.gps_week(), p.t_s(), leap_seconds);
  return json{{"timestamp", {{"sec", t.sec}, {"nsec", t.nsec}}},
              {"frame_id", p.device_id()},
              {"latitude", p.latitude_deg()},
              {"longitude", p.longitude_deg()},
              {"altitude", p.height_m()},
              {"position_covariance", covariance_ne_to_enu(ne, up_variance_m2)},
              {"position_covariance_type", covariance_type(ne)}};
}

json status_to_json(const wns::msg::FusionStatus& s) {
  return json{{"device_id", s.device_id()},
              {"t_s", s.t_s()},
              {"mode", mode_name(s.mode())},
              {"steps", s.steps()},
              {"epochs", s.epochs()},
              {"measurements_used", s.measurements_used()},
              {"measurements_rejected", s.measurements_rejected()},
              {"nis_mean_per_dof", s.nis_mean_per_dof()},
              {"last_gnss_t_s", s.last_gnss_t_s()},
              {"gnss_gap_s", s.gnss_gap_s()},
              {"steps_rejected", s.steps_rejected()},
              {"epochs_rejected", s.epochs_rejected()},
              {"last_warning", s.last_warning()}};
}

json step_to_json(const wns::msg::StepEvent& s) {
  return json{{"device_id", s.device_id()},
              {"gps_week", s.gps_week()},
              {"t_s", s.t_s()},
              {"index", s.index()},
              {"frequency_hz", s.frequency_hz()},
              {"length_m", s.length_m()},
              {"heading_increment_rad", s.heading_increment_rad()},
              {"duration_s", s.duration_s()},
              {"quality", s.quality()}};
}

json gnss_epoch_to_json(const wns::msg::GnssEpoch& e) {
  json sats = json::array();
  for (const auto& s : e.satellites()) {
    sats.push_back({{"id", std::string(1, s.system()) + (s.prn() < 10 ? "0" : "") + std::to_string(s.prn())},
                    {"cn0_dbhz", s.cn0_dbhz()},
                    {"elevation_rad", s.elevation_rad()},
                    {"has_doppler", s.has_doppler()}});
  }
  return json{{"device_id", e.device_id()},
              {"gps_week", e.gps_week()},
              {"t_s", e.t_s()},
              {"epoch_number", e.epoch_number()},
              {"satellites", sats}};
}

const std::string& pose_schema() {
  static const std::string s = object_schema("wns.msg.NavPose", {{"device_id", "string"},
                                                                 {"gps_week", "integer"},
                                                                 {"t_s", "number"},
                                                                 {"step_index", "integer"},
                                                                 {"latitude_deg", "number"},
                                                                 {"longitude_deg", "number"},
                                                                 {"height_m", "number"},
                                                                 {"moved_north_m", "number"},
                                                                 {"moved_east_m", "number"},
                                                                 {"velocity_north_mps", "number"},
                                                                 {"velocity_east_mps", "number"},
                                                                 {"heading_rad", "number"},
                                                                 {"step_length_m", "number"},
                                                                 {"gyro_bias_radps", "number"},
                                                                 {"clock_bias_m", "number"},
                                                                 {"clock_drift_mps", "number"},
                                                                 {"position_covariance_m2", number_array(4)},
                                                                 {"heading_sigma_rad", "number"},
                                                                 {"satellites_used", "integer"},
                                                                 {"satellites_rejected", "integer"},
                                                                 {"mode", mode_enum()}})
                                   .dump();
  return s;
}

const std::string& location_fix_schema() {
  // The fields of foxglove.LocationFix this bridge fills.
  static const std::string s =
      object_schema("foxglove.LocationFix",
                    {{"timestamp", object_schema("time", {{"sec", "integer"}, {"nsec", "integer"}})},
                     {"frame_id", "string"},
                     {"latitude", "number"},
                     {"longitude", "number"},
                     {"altitude", "number"},
                     {"position_covariance", number_array(9)},
                     {"position_covariance_type", json{{"type", "integer"}, {"enum", {0, 1, 2, 3}}}}})
          .dump();
  return s;
}

json pose_history_point(const wns::msg::NavPose& p) {
  return json{{"step", p.step_index()},       {"t_s", p.t_s()},
              {"north_m", p.moved_north_m()}, {"east_m", p.moved_east_m()},
              {"lat_deg", p.latitude_deg()},  {"lon_deg", p.longitude_deg()},
              {"mode", mode_name(p.mode())}};
}

const std::string& track_history_schema() {
  static const std::string s =
      object_schema("wns.dashboard.TrackHistory",
                    {{"device_id", "string"},
                     {"points_seen", "integer"},
                     {"stride", "integer"},
                     {"points", json{{"type", "array"},
                                     {"items", object_schema("wns.dashboard.TrackPoint", {{"step", "integer"},
                                                                                          {"t_s", "number"},
                                                                                          {"north_m", "number"},
                                                                                          {"east_m", "number"},
                                                                                          {"lat_deg", "number"},
                                                                                          {"lon_deg", "number"},
                                                                                          {"mode", mode_enum()}})}}}})
          .dump();
  return s;
}

const std::string& status_schema() {
  static const std::string s = object_schema("wns.msg.FusionStatus", {{"device_id", "string"},
                                                                      {"t_s", "number"},
                                                                      {"mode", mode_enum()},
                                                                      {"steps", "integer"},
                                                                      {"epochs", "integer"},
                                                                      {"measurements_used", "integer"},
                                                                      {"measurements_rejected", "integer"},
                                                                      {"nis_mean_per_dof", "number"},
                                                                      {"last_gnss_t_s", "number"},
                                                                      {"gnss_gap_s", "number"},
                                                                      {"steps_rejected", "integer"},
                                                                      {"epochs_rejected", "integer"},
                                                                      {"last_warning", "string"}})
                                   .dump();
  return s;
}

const std::string& step_schema() {
  static const std::string s = object_schema("wns.msg.StepEvent", {{"device_id", "string"},
                                                                   {"gps_week", "integer"},
                                                                   {"t_s", "number"},
                                                                   {"index", "integer"},
                                                                   {"frequency_hz", "number"},
                                                                   {"length_m", "number"},
                                                                   {"heading_increment_rad", "number"},
                                                                   {"duration_s", "number"},
                                                                   {"quality", "number"}})
                                   .dump();
  return s;
}

const std::string& gnss_epoch_schema() {
  static const std::string s =
      object_schema("wns.dashboard.GnssEpochSummary",
                    {{"device_id", "string"},
                     {"gps_week", "integer"},
                     {"t_s", "number"},
                     {"epoch_number", "integer"},
                     {"satellites", json{{"type", "array"},
                                         {"items", object_schema("satellite", {{"id", "string"},
                                                                               {"cn0_dbhz", "number"},
                                                                               {"elevation_rad", "number"},
                                                                               {"has_doppler", "boolean"}})}}}})
          .dump();
  return s;
}

}  // namespace wns::dashboard

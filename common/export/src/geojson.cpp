// GeoJSON (RFC 7946): positions are [longitude, latitude, height] (3.1.1),
// no "crs" member (WGS-84 is implied, 4), a LineString has two or more
// positions (3.1.4), so a single pose is a Point.
#include "wns/export/utc.hpp"
#include "wns/export/writers.hpp"

#include "text.hpp"

namespace wns::exports {

namespace {

std::string position(const TrackPoint& p) {
  return text::format("[%.9f, %.9f, %.3f]", p.longitude_deg, p.latitude_deg, p.height_m);
}

template <class F>
void array(std::ostream& out, const char* name, const Track& t, F value) {
  out << ", " << text::json_string(name) << ": [";
  for (std::size_t i = 0; i < t.points.size(); ++i) out << (i ? ", " : "") << value(t.points[i]);
  out << "]";
}

}  // namespace

void write_geojson(std::ostream& out, const std::vector<Track>& tracks) {
  out << "{\"type\": \"FeatureCollection\", \"features\": [";
  bool first = true;
  for (const Track& t : tracks) {
    if (t.points.empty()) continue;
    out << (first ? "\n" : ",\n");
    first = false;
    out << "{\"type\": \"Feature\", \"geometry\": ";
    if (t.points.size() == 1) {
      out << "{\"type\": \"Point\", \"coordinates\": " << position(t.points.front()) << "}";
    } else {
      out << "{\"type\": \"LineString\", \"coordinates\": [";
      for (std::size_t i = 0; i < t.points.size(); ++i) out << (i ? ", " : "") << position(t.points[i]);
      out << "]}";
    }
    const ModeCounts m = count_modes(t);
    const auto utc = [](const TrackPoint& p) { return "\"" + iso8601(gps_to_utc(p.gps_week, p.tow_s, 3)) + "\""; };
    out << ", \"properties\": {\"device_id\": " << text::json_string(t.device_id) << ", \"poses\": " << t.points.size()
        << ", \"modes\": {\"initializing\": " << m.initializing << ", \"tightly_coupled\": " << m.tightly_coupled
        << ", \"dead_reckoning\": " << m.dead_reckoning << "}"
        << ", \"start_time\": " << utc(t.points.front()) << ", \"end_time\": " << utc(t.points.back())
        << ", \"height_reference\": \"WGS-84 ellipsoid\"";
    array(out, "times", t, utc);
    array(out, "steps", t, [](const TrackPoint& p) { return std::to_string(p.step_index); });
    array(out, "point_modes", t, [](const TrackPoint& p) { return std::string("\"") + mode_name(p.mode) + "\""; });
    array(out, "sigma_north_m", t, [](const TrackPoint& p) { return text::format("%.4f", p.sigma_north_m()); });
    array(out, "sigma_east_m", t, [](const TrackPoint& p) { return text::format("%.4f", p.sigma_east_m()); });
    array(out, "cov_north_east_m2", t, [](const TrackPoint& p) { return text::format("%.6f", p.cov_ne_m2); });
    out << "}}";
  }
  out << "\n]}\n";
}

}  // namespace wns::exports

// KML 2.2 (OGC 07-147r2): Placemark children in the schema's order (name,
// description, TimeSpan, ExtendedData, geometry); coordinates lon,lat,alt.
#include "wns/export/utc.hpp"
#include "wns/export/writers.hpp"

#include "text.hpp"

#include <algorithm>
#include <cmath>

namespace wns::exports {

namespace {

void data(std::ostream& out, const char* name, const std::string& value) {
  out << "        <Data name=\"" << name << "\"><value>" << value << "</value></Data>\n";
}

std::string coordinate(const TrackPoint& p) {
  return text::format("%.9f,%.9f,%.3f", p.longitude_deg, p.latitude_deg, p.height_m);
}

}  // namespace

void write_kml(std::ostream& out, const std::vector<Track>& tracks) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
         "  <Document>\n"
         "    <name>wns-export</name>\n";
  for (const Track& t : tracks) {
    if (t.points.empty()) continue;
    const ModeCounts m = count_modes(t);
    double sigma_max_m = 0.0;
    for (const TrackPoint& p : t.points) sigma_max_m = std::max(sigma_max_m, std::sqrt(p.cov_nn_m2 + p.cov_ee_m2));
    const std::string begin = iso8601(gps_to_utc(t.points.front().gps_week, t.points.front().tow_s, 3));
    const std::string end = iso8601(gps_to_utc(t.points.back().gps_week, t.points.back().tow_s, 3));
    out << "    <Placemark>\n      <name>" << text::xml_escape(t.device_id) << "</name>\n"
        << "      <description>" << t.points.size() << " poses from " << begin << " to " << end
        << "; heights WGS-84 ellipsoidal</description>\n"
        << "      <TimeSpan><begin>" << begin << "</begin><end>" << end << "</end></TimeSpan>\n"
        << "      <ExtendedData>\n";
    data(out, "poses", std::to_string(t.points.size()));
    data(out, "initializing", std::to_string(m.initializing));
    data(out, "tightly_coupled", std::to_string(m.tightly_coupled));
    data(out, "dead_reckoning", std::to_string(m.dead_reckoning));
    data(out, "sigma_horizontal_max_m", text::format("%.4f", sigma_max_m));
    out << "      </ExtendedData>\n";
    if (t.points.size() == 1) {
      out << "      <Point><coordinates>" << coordinate(t.points.front()) << "</coordinates></Point>\n";
    } else {
      out << "      <LineString>\n        <coordinates>\n";
      for (const TrackPoint& p : t.points) out << "          " << coordinate(p) << "\n";
      out << "        </coordinates>\n      </LineString>\n";
    }
    out << "    </Placemark>\n";
  }
  out << "  </Document>\n</kml>\n";
}

}  // namespace wns::exports

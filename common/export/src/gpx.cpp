// GPX 1.1 (https://www.topografix.com/GPX/1/1/): the trkpt children in the
// schema's order (ele, time, sat, extensions).
#include "wns/export/utc.hpp"
#include "wns/export/writers.hpp"

#include "text.hpp"

namespace wns::exports {

namespace {
constexpr double kRadToDeg = 57.29577951308232;
}

void write_gpx(std::ostream& out, const std::vector<Track>& tracks) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<gpx version=\"1.1\" creator=\"wns-export\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
         "xmlns:wns=\"urn:wns-gps:gpx:1\">\n"
         "  <metadata>\n"
         "    <desc>wns-gps fused poses. ele: WGS-84 ellipsoidal height (no geoid model). The 1-sigma position "
         "uncertainty (m) is in each point's wns:pose extension; hdop is not given.</desc>\n"
         "  </metadata>\n";
  for (const Track& t : tracks) {
    out << "  <trk>\n    <name>" << text::xml_escape(t.device_id) << "</name>\n    <trkseg>\n";
    for (const TrackPoint& p : t.points) {
      out << text::format("      <trkpt lat=\"%.9f\" lon=\"%.9f\">\n", p.latitude_deg, p.longitude_deg)
          << text::format("        <ele>%.3f</ele>\n", p.height_m) << "        <time>"
          << iso8601(gps_to_utc(p.gps_week, p.tow_s, 3)) << "</time>\n"
          << text::format("        <sat>%u</sat>\n", p.satellites_used) << "        <extensions>\n          <wns:pose>"
          << text::format("<wns:step>%llu</wns:step>", static_cast<unsigned long long>(p.step_index)) << "<wns:mode>"
          << mode_name(p.mode) << "</wns:mode>"
          << text::format("<wns:sigma_north_m>%.4f</wns:sigma_north_m>", p.sigma_north_m())
          << text::format("<wns:sigma_east_m>%.4f</wns:sigma_east_m>", p.sigma_east_m())
          << text::format("<wns:cov_north_east_m2>%.6f</wns:cov_north_east_m2>", p.cov_ne_m2)
          << text::format("<wns:heading_deg>%.4f</wns:heading_deg>", p.heading_rad * kRadToDeg)
          << text::format("<wns:heading_sigma_deg>%.4f</wns:heading_sigma_deg>", p.heading_sigma_rad * kRadToDeg)
          << text::format("<wns:satellites_rejected>%u</wns:satellites_rejected>", p.satellites_rejected)
          << "</wns:pose>\n        </extensions>\n      </trkpt>\n";
    }
    out << "    </trkseg>\n  </trk>\n";
  }
  out << "</gpx>\n";
}

}  // namespace wns::exports

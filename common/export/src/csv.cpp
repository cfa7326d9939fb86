#include "wns/export/utc.hpp"
#include "wns/export/writers.hpp"

#include "text.hpp"

namespace wns::exports {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void write_csv(std::ostream& out, const std::vector<Track>& tracks) {
  out << "device_id,gps_week,tow_s,utc,step,mode,latitude_deg,longitude_deg,height_m,north_m,east_m,"
         "velocity_north_mps,velocity_east_mps,heading_deg,step_length_m,cov_nn_m2,cov_ne_m2,cov_ee_m2,"
         "sigma_north_m,sigma_east_m,heading_sigma_deg,satellites_used,satellites_rejected\n";
  for (const Track& t : tracks) {
    const std::string id = csv_field(t.device_id);
    for (const TrackPoint& p : t.points) {
      out << id << ',' << p.gps_week << text::format(",%.3f,", p.tow_s) << iso8601(gps_to_utc(p.gps_week, p.tow_s, 3))
          << ',' << p.step_index << ',' << mode_name(p.mode)
          << text::format(",%.9f,%.9f,%.3f", p.latitude_deg, p.longitude_deg, p.height_m)
          << text::format(",%.4f,%.4f,%.4f,%.4f", p.north_m, p.east_m, p.velocity_north_mps, p.velocity_east_mps)
          << text::format(",%.4f,%.4f", p.heading_rad * kRadToDeg, p.step_length_m)
          << text::format(",%.6f,%.6f,%.6f", p.cov_nn_m2, p.cov_ne_m2, p.cov_ee_m2)
          << text::format(",%.4f,%.4f,%.4f", p.sigma_north_m(), p.sigma_east_m(), p.heading_sigma_rad * kRadToDeg)
          << ',' << p.satellites_used << ',' << p.satellites_rejected << '\n';
    }
  }
}

}  // namespace wns::exports

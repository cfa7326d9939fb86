#include "wns/gnss/pos_writer.hpp"

#include <wns/nav/geodesy.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wns::gnss {

namespace {
// sign(c) sqrt(|c|), with +0 for a zero of either sign.
double signed_sqrt(double c) { return c < 0.0 ? -std::sqrt(-c) : std::sqrt(c) + 0.0; }

std::string time_text(const GpsTime& t) {
  // Rounded to the millisecond before splitting into calendar fields.
  const GpsTime tr{t.week, std::round(t.tow_s * 1000.0) / 1000.0};
  const CalendarTime c = calendar_from_gps_time(add_seconds(tr, 0.0));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d/%02d/%02d %02d:%02d:%06.3f", c.year, c.month, c.day, c.hour, c.minute,
                std::round(c.second * 1000.0) / 1000.0);
  return buf;
}
}  // namespace

void write_pos_header(std::ostream& out, const PosHeader& h) {
  out << "% program   : " << h.program << "\n";
  for (const std::string& in : h.inputs) out << "% inp file  : " << in << "\n";
  out << "% pos mode  : " << h.mode << "\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", h.elevation_mask_deg);
  out << "% elev mask : " << buf << " deg\n";
  out << "% ionos opt : " << h.ionosphere << "\n";
  out << "% tropo opt : " << h.troposphere << "\n";
  out << "% ephemeris : broadcast\n";
  out << "% navi sys  : " << h.systems << "\n";
  out << "%\n";
  out << "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n";
  out << "%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  "
         "sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n";
}

void write_pos_record(std::ostream& out, const PosRecord& r) {
  const wns::nav::Geodetic g = wns::nav::geodetic_from_ecef(r.r_ecef_m);
  const Eigen::Matrix3d& c = r.covariance_ned_m2;  // N, E, D; RTKLIB's up = -down
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s %14.9f %14.9f %10.4f %3d %3d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %6.2f %6.1f\n",
                time_text(r.time).c_str(), g.lat_rad * wns::nav::kRadToDeg, g.lon_rad * wns::nav::kRadToDeg, g.height_m,
                r.quality, r.satellites, std::sqrt(c(0, 0)), std::sqrt(c(1, 1)), std::sqrt(c(2, 2)),
                signed_sqrt(c(0, 1)), signed_sqrt(-c(1, 2)), signed_sqrt(-c(2, 0)), 0.0, 0.0);
  out << buf;
}

AccuracyStats accuracy_against(const std::vector<Eigen::Vector3d>& r_ecef_m, const Eigen::Vector3d& truth_ecef_m) {
  AccuracyStats s;
  if (r_ecef_m.empty()) return s;
  const wns::nav::Geodetic g = wns::nav::geodetic_from_ecef(truth_ecef_m);
  const Eigen::Matrix3d ned = wns::nav::LocalFrame::ned_from_ecef_rotation(g);
  std::vector<double> horizontal;
  double h2 = 0.0;
  double v2 = 0.0;
  for (const Eigen::Vector3d& r : r_ecef_m) {
    const Eigen::Vector3d d = ned * (r - truth_ecef_m);
    const double h = std::hypot(d.x(), d.y());
    horizontal.push_back(h);
    h2 += h * h;
    v2 += d.z() * d.z();
    s.mean_north_m += d.x();
    s.mean_east_m += d.y();
    s.mean_up_m -= d.z();
  }
  const double n = static_cast<double>(r_ecef_m.size());
  s.epochs = static_cast<int>(r_ecef_m.size());
  s.horizontal_rms_m = std::sqrt(h2 / n);
  s.vertical_rms_m = std::sqrt(v2 / n);
  s.mean_north_m /= n;
  s.mean_east_m /= n;
  s.mean_up_m /= n;
  std::sort(horizontal.begin(), horizontal.end());
  const std::size_t k = horizontal.size();
  s.horizontal_median_m = k % 2 == 1 ? horizontal[k / 2] : 0.5 * (horizontal[k / 2 - 1] + horizontal[k / 2]);
  s.horizontal_max_m = horizontal.back();
  return s;
}

}  // namespace wns::gnss

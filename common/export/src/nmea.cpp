// NMEA 0183 (v2.3 field layout, which added the RMC mode indicator).
//   $GPGGA,hhmmss.ss,ddmm.mmmmmm,N,dddmm.mmmmmm,E,q,nn,hdop,alt,M,sep,M,age,station*CS
//   $GPRMC,hhmmss.ss,S,ddmm.mmmmmm,N,dddmm.mmmmmm,E,knots,course,ddmmyy,magvar,E/W,mode*CS
// CS: two upper-case hex digits, the XOR of every character between $ and *.
#include "wns/export/utc.hpp"
#include "wns/export/writers.hpp"

#include "text.hpp"

#include <cmath>

namespace wns::exports {

namespace {

constexpr double kRadToDeg = 57.29577951308232;
constexpr double kMpsToKnots = 3600.0 / 1852.0;  // 1 knot = 1852 m/h
constexpr long long kMicroMinutesPerDegree = 60LL * 1000000;

// Degrees as (d)ddmm.mmmmmm and a hemisphere letter, rounded once in
// micro-minutes so that 59.9999996' carries into the degrees.
std::string angle(double deg, int degree_digits, char positive, char negative) {
  const long long u = std::llround(std::fabs(deg) * static_cast<double>(kMicroMinutesPerDegree));
  const long long d = u / kMicroMinutesPerDegree;
  const long long rest = u % kMicroMinutesPerDegree;
  return text::format("%0*lld%02lld.%06lld,%c", degree_digits, d, rest / 1000000, rest % 1000000,
                      deg < 0.0 ? negative : positive);
}

}  // namespace

unsigned nmea_checksum(const std::string& body) {
  unsigned cs = 0;
  for (const char c : body) cs ^= static_cast<unsigned char>(c);
  return cs;
}

std::string nmea_sentence(const std::string& body) { return "$" + body + text::format("*%02X", nmea_checksum(body)); }

void write_nmea(std::ostream& out, const Track& track) {
  for (const TrackPoint& p : track.points) {
    const UtcTime u = gps_to_utc(p.gps_week, p.tow_s, 2);
    const std::string hms =
        text::format("%02d%02d%02d.%02lld", u.hour, u.minute, u.second, static_cast<long long>(u.fraction));
    const std::string lat = angle(p.latitude_deg, 2, 'N', 'S');
    const std::string lon = angle(p.longitude_deg, 3, 'E', 'W');
    const int quality = p.mode == Mode::kTightlyCoupled ? 1 : p.mode == Mode::kDeadReckoning ? 6 : 0;
    out << nmea_sentence(text::format("GPGGA,%s,%s,%s,%d,%02u,,%.3f,M,,M,,", hms.c_str(), lat.c_str(), lon.c_str(),
                                      quality, p.satellites_used, p.height_m))
        << "\r\n";
    // Course over ground from the velocity; at rest (below 1 mm/s) the heading.
    const double speed_mps = std::hypot(p.velocity_north_mps, p.velocity_east_mps);
    double course_deg = speed_mps > 1e-3 ? std::atan2(p.velocity_east_mps, p.velocity_north_mps) * kRadToDeg
                                         : p.heading_rad * kRadToDeg;
    course_deg = std::fmod(course_deg, 360.0);
    if (course_deg < 0.0) course_deg += 360.0;
    if (course_deg >= 359.995) course_deg = 0.0;  // would print as 360.00
    const char status = p.mode == Mode::kInitializing ? 'V' : 'A';
    const char mode = p.mode == Mode::kTightlyCoupled ? 'A' : p.mode == Mode::kDeadReckoning ? 'E' : 'N';
    out << nmea_sentence(text::format("GPRMC,%s,%c,%s,%s,%.3f,%.2f,%02d%02d%02d,,,%c", hms.c_str(), status, lat.c_str(),
                                      lon.c_str(), speed_mps * kMpsToKnots, course_deg, u.day, u.month, u.year % 100,
                                      mode))
        << "\r\n";
  }
}

}  // namespace wns::exports

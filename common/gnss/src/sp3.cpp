#include "wns/gnss/sp3.hpp"

#include "open_file.hpp"
#include "wns/gnss/fields.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

// An epoch header line: (A2, I4, 4(1X,I2), 1X, F11.8).
constexpr CalendarColumns kEpochColumns{3, 4, 8, 11, 14, 17, 20, 11, false, false};

}  // namespace

Sp3File parse_sp3(std::istream& in, const std::string& file_name) {
  Sp3File out;
  std::string line;
  long n = 0;
  bool have_epoch = false;
  GpsTime epoch;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 1 && (line.size() < 2 || line[0] != '#')) {
      out.errors.push_back(ParseError{file_name, n, "not an SP3 file"});
      return out;
    }
    if (line.rfind("%c", 0) == 0 && n <= 13 && column(line, 9, 3) != "ccc") out.time_system = column(line, 9, 3);
    if (line.rfind("EOF", 0) == 0) break;
    if (line.rfind("* ", 0) == 0) {
      const auto time = parse_calendar(line, kEpochColumns);
      have_epoch = time && is_valid_calendar(*time);
      if (!have_epoch) {
        out.errors.push_back(ParseError{file_name, n, "bad epoch line; its records dropped"});
        continue;
      }
      epoch = gps_time_from_calendar(*time);
      continue;
    }
    if (line.size() > 1 && line[0] == 'P' && line[1] != ' ') {
      if (!have_epoch) continue;
      Sp3Record r;
      r.time = epoch;
      r.system = line[1];
      const auto prn = parse_int(column(line, 2, 2));
      const auto x = parse_real(column(line, 4, 14));
      const auto yy = parse_real(column(line, 18, 14));
      const auto z = parse_real(column(line, 32, 14));
      const auto clk = parse_real(column(line, 46, 14));
      if (!prn || !x || !yy || !z) {
        out.errors.push_back(ParseError{file_name, n, "bad position record; dropped"});
        continue;
      }
      if (*x == 0.0 && *yy == 0.0 && *z == 0.0) continue;  // SP3: zero position means no value
      r.prn = *prn;
      r.r_ecef_m = Eigen::Vector3d(*x, *yy, *z) * 1e3;
      // Every navigation satellite is within 50 000 km of the Earth's centre; 10^6 km is no orbit.
      if (!r.r_ecef_m.allFinite() || r.r_ecef_m.norm() > 1e9) {
        out.errors.push_back(ParseError{file_name, n, "position not that of a satellite (over 10^6 km); dropped"});
        continue;
      }
      if (clk && std::abs(*clk) < 999999.0) {
        r.has_clock = true;
        r.clock_s = *clk * 1e-6;
      }
      out.records.push_back(r);
    }
  }
  return out;
}

Sp3File read_sp3(const std::string& path) {
  return parse_opened_file<Sp3File>(path, [&path](std::istream& in) { return parse_sp3(in, path); });
}

}  // namespace wns::gnss

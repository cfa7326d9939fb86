#include "wns/gnss/rinex_nav.hpp"

#include "open_file.hpp"
#include "wns/gnss/fields.hpp"

#include <cmath>
#include <optional>

namespace wns::gnss {

namespace {

std::string label_of(const std::string& line) { return trim_right(column(line, 60, 20)); }

int record_lines(char system) {
  switch (system) {
    case 'G':
    case 'E':
    case 'C':
    case 'J':
    case 'I': return 8;
    case 'R':
    case 'S': return 4;
    default: return 0;
  }
}

// A field of the broadcast orbit lines is optional when RINEX marks it spare
// or when it is a flag this decoder does not use.
bool optional_field(int row, int col) {
  if (row == 5 && (col == 1 || col == 3)) return true;  // L2 codes / data sources, L2 P flag / spare
  return row == 7 && col >= 1;                          // fit interval / AODC, spares
}

// Where the fields of a record's first line stand (0-based columns):
//   RINEX 2: (I2,1X,I2.2,4(1X,I2),F5.1,3D19.12), the system that of the file
//   RINEX 3: (A1,I2.2,1X,I4,5(1X,I2.2),3D19.12)
struct RecordColumns {
  std::size_t prn;
  CalendarColumns toc;
  std::size_t value0;  ///< the first clock field
  std::size_t cont0;   ///< the indent of the continuation lines
};
constexpr RecordColumns kRecordV2{0, {3, 2, 6, 9, 12, 15, 17, 5, true, false}, 22, 3};
constexpr RecordColumns kRecordV3{1, {4, 4, 9, 12, 15, 18, 21, 2, false, true}, 23, 4};

class Parser {
 public:
  Parser(std::istream& in, const std::string& name, NavFile& out) : lines_(in), name_(name), out_(out) {}

  void run() {
    if (!read_header()) return;
    std::string line;
    while (lines_.next(line)) {
      if (trim_right(line).empty()) continue;
      record(line);
    }
  }

 private:
  void error(long line, const std::string& msg) { out_.errors.push_back(ParseError{name_, line, msg}); }

  void read_iono(const std::string& line, std::size_t start, std::array<double, 4>& into, bool& ok_flag, int n = 4) {
    bool ok = true;
    for (int k = 0; k < n; ++k) {
      const auto v = parse_real(column(line, start + 12 * static_cast<std::size_t>(k), 12));
      if (!v) ok = false;
      else into[static_cast<std::size_t>(k)] = *v;
    }
    if (!ok) error(lines_.line_no(), "ionosphere parameters are not numbers; not used");
    ok_flag = ok;
  }

  bool read_header() {
    std::string line;
    if (!lines_.next(line) || label_of(line) != "RINEX VERSION / TYPE") {
      error(lines_.line_no(), "first line is not RINEX VERSION / TYPE; not a RINEX file");
      return false;
    }
    const auto v = parse_real(column(line, 0, 9));
    if (!v || *v < 2.0 || *v >= 4.0) {
      error(lines_.line_no(), "unsupported RINEX version '" + column(line, 0, 9) + "'");
      return false;
    }
    const std::string type = column(line, 20, 1);
    if (type != "N") {
      error(lines_.line_no(), "not a GPS or mixed navigation file (type '" + type + "')");
      return false;
    }
    version_ = *v;
    out_.version = *v;
    const std::string sys = column(line, 40, 1);
    default_system_ = (version_ < 3.0 || sys.empty() || sys == " " || sys == "M") ? 'G' : sys[0];
    bool alpha_ok = false;
    bool beta_ok = false;
    bool bds_a = false;
    bool bds_b = false;
    while (lines_.next(line)) {
      const std::string label = label_of(line);
      if (label == "END OF HEADER") {
        out_.klobuchar_gps.valid = alpha_ok && beta_ok;
        out_.klobuchar_bds.valid = bds_a && bds_b;
        return true;
      }
      if (label == "ION ALPHA") {
        read_iono(line, 2, out_.klobuchar_gps.alpha, alpha_ok);
      } else if (label == "ION BETA") {
        read_iono(line, 2, out_.klobuchar_gps.beta, beta_ok);
      } else if (label == "IONOSPHERIC CORR") {
        const std::string what = column(line, 0, 4);
        if (what == "GPSA") read_iono(line, 5, out_.klobuchar_gps.alpha, alpha_ok);
        if (what == "GPSB") read_iono(line, 5, out_.klobuchar_gps.beta, beta_ok);
        if (what == "BDSA") read_iono(line, 5, out_.klobuchar_bds.alpha, bds_a);
        if (what == "BDSB") read_iono(line, 5, out_.klobuchar_bds.beta, bds_b);
        if (what == "GAL ") {
          std::array<double, 4> a{};
          bool ok = false;
          read_iono(line, 5, a, ok, 3);
          if (ok) out_.nequick_gal = {a[0], a[1], a[2]};
        }
      } else if (label == "LEAP SECONDS") {
        if (const auto l = parse_int(column(line, 0, 6))) out_.leap_seconds = *l;
      }
    }
    error(lines_.line_no(), "file ends inside the header (no END OF HEADER)");
    return false;
  }

  // The satellite and epoch of a record's first line, and where its values start.
  struct FirstLine {
    char system = ' ';
    int prn = 0;
    CalendarTime toc;
    std::size_t value0 = 0;  ///< column of the first clock field
    std::size_t cont0 = 0;   ///< columns of indent of the continuation lines
    bool ok = false;         ///< satellite and epoch read
  };
  FirstLine first_line(const std::string& first) const {
    const RecordColumns& c = version_ >= 3.0 ? kRecordV3 : kRecordV2;
    FirstLine f;
    f.system = version_ >= 3.0 ? first[0] : default_system_;
    const auto p = parse_int(column(first, c.prn, 2));
    const auto toc = parse_calendar(first, c.toc);
    f.ok = p && toc;
    if (f.ok) {
      f.prn = *p;
      f.toc = *toc;
    }
    f.value0 = c.value0;
    f.cont0 = c.cont0;
    return f;
  }

  void record(const std::string& first) {
    const long start = lines_.line_no();
    const auto [system, prn, toc, value0, cont0, first_ok] = first_line(first);
    bool ok = first_ok;
    const int n_lines = record_lines(system);
    if (n_lines == 0) {
      error(start, std::string("unknown record '") + column(first, 0, 3) + "'; skipping to the next record");
      skip_continuation(cont0);
      return;
    }
    if (!ok) error(start, "bad satellite or epoch in the record's first line; record dropped");
    double v[8][4] = {};
    const std::string sat = std::string(1, system) + std::to_string(prn);
    for (int k = 0; k < 3 && ok; ++k) {
      const auto x = parse_real(column(first, value0 + 19 * static_cast<std::size_t>(k), 19));
      if (!x) {
        error(start, "clock field " + std::to_string(k + 1) + " of " + sat + " is not a number; record dropped");
        ok = false;
      } else {
        v[0][k + 1] = *x;
      }
    }
    for (int row = 1; row < n_lines; ++row) {
      std::string l;
      if (!lines_.next(l)) {
        error(start, sat + ": file ends inside the record (" + std::to_string(row) + " of " + std::to_string(n_lines) +
                         " lines); record dropped");
        return;
      }
      if (!is_blank(column(l, 0, cont0))) {
        error(lines_.line_no(), sat + ": record of line " + std::to_string(start) +
                                    " ends early (a new record starts here); record dropped");
        lines_.push_back(l);
        return;
      }
      if (system == 'R' || system == 'S') continue;
      for (int col = 0; col < 4; ++col) {
        const std::string f = column(l, cont0 + 19 * static_cast<std::size_t>(col), 19);
        if (is_blank(f) && optional_field(row, col)) continue;
        const auto x = parse_real(f);
        if (!x) {
          if (ok) {
            error(lines_.line_no(), sat + ": orbit field " + std::to_string(row) + "." + std::to_string(col + 1) +
                                        " is " + (is_blank(f) ? "blank" : "not a number ('" + f + "')") +
                                        "; record dropped");
          }
          ok = false;
        } else {
          v[row][col] = *x;
        }
      }
    }
    if (system == 'R' || system == 'S') {
      ++out_.skipped_records;
      return;
    }
    if (!ok) return;
    if (const char* why = out_of_range(system, toc, v)) {
      error(start, sat + ": " + why + "; record dropped");
      return;
    }
    out_.ephemerides.push_back(make_ephemeris(system, prn, toc, v, start));
  }

  void skip_continuation(std::size_t cont0) {
    std::string l;
    while (lines_.next(l)) {
      if (!is_blank(column(l, 0, cont0))) {
        lines_.push_back(l);
        return;
      }
    }
  }

  // What make_ephemeris converts to times and integers must be in range:
  // the epoch a date, toe a time of week, the week, health and (Galileo)
  // data sources whole numbers the conversions hold. Returns the reason, or nullptr.
  static const char* out_of_range(char system, const CalendarTime& toc, const double v[8][4]) {
    const auto whole = [](double x, double max) { return x >= 0.0 && x <= max && x == std::floor(x); };
    if (!is_valid_calendar(toc)) return "epoch is not a date and time";
    if (!(v[3][0] >= 0.0 && v[3][0] <= kSecondsPerWeek_s)) return "toe is not a time of week";
    if (!whole(v[5][2], 65535.0)) return "week is not a week number";
    if (!whole(v[6][1], 2147483647.0)) return "health is not a whole number";
    if (system == 'E' && !whole(v[5][1], 2147483647.0)) return "data sources is not a whole number";
    return nullptr;
  }

  static Ephemeris make_ephemeris(char system, int prn, const CalendarTime& toc, const double v[8][4], long line) {
    Ephemeris e;
    e.system = system;
    e.prn = prn;
    e.line = line;
    e.af0_s = v[0][1];
    e.af1_sps = v[0][2];
    e.af2_sps2 = v[0][3];
    e.iode = v[1][0];
    e.crs_m = v[1][1];
    e.delta_n_radps = v[1][2];
    e.m0_rad = v[1][3];
    e.cuc_rad = v[2][0];
    e.e = v[2][1];
    e.cus_rad = v[2][2];
    e.sqrt_a_sqrtm = v[2][3];
    e.toe_sow_s = v[3][0];
    e.cic_rad = v[3][1];
    e.omega0_rad = v[3][2];
    e.cis_rad = v[3][3];
    e.i0_rad = v[4][0];
    e.crc_m = v[4][1];
    e.omega_rad = v[4][2];
    e.omega_dot_radps = v[4][3];
    e.idot_radps = v[5][0];
    e.data_sources = system == 'E' ? static_cast<int>(v[5][1]) : 0;
    e.week = static_cast<int>(v[5][2]);
    e.accuracy_m = v[6][0];
    e.health = static_cast<int>(v[6][1]);
    e.tgd_s = v[6][2];
    e.tgd2_s = system == 'E' || system == 'C' ? v[6][3] : 0.0;
    e.iodc = system == 'G' || system == 'J' ? v[6][3] : 0.0;
    e.transmission_sow_s = v[7][0];
    e.fit_interval_h = system == 'G' || system == 'J' ? v[7][1] : 0.0;
    // Clock time: the record's epoch in the system's time scale.
    const double to_gps_s = system == 'C' ? -kBdtMinusGpst_s : 0.0;
    e.toc = add_seconds(gps_time_from_calendar(toc), to_gps_s);
    const GpsTime toe = system == 'C' ? gps_time_from_bdt(e.week, e.toe_sow_s) : GpsTime{e.week, e.toe_sow_s};
    // The broadcast week goes with toe; when toe and toc straddle a week
    // boundary some writers give toc's week. toe is taken in the week that
    // puts it within half a week of toc.
    e.toe = within_half_week_of(toe, e.toc);
    return e;
  }

  LineReader lines_;
  std::string name_;
  NavFile& out_;
  double version_ = 0.0;
  char default_system_ = 'G';
};

}  // namespace

NavFile parse_rinex_nav(std::istream& in, const std::string& file_name) {
  NavFile out;
  Parser(in, file_name, out).run();
  return out;
}

NavFile read_rinex_nav(const std::string& path) {
  return parse_opened_file<NavFile>(path, [&path](std::istream& in) { return parse_rinex_nav(in, path); });
}

}  // namespace wns::gnss

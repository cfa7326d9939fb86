#include "wns/gnss/rinex_obs.hpp"

#include "open_file.hpp"
#include "wns/gnss/fields.hpp"
#include "wns/gnss/signals.hpp"

#include <algorithm>
#include <optional>

namespace wns::gnss {

// Codes are three characters: compared in a loop, which costs less than a call of memcmp each.
const ObsValue* ObsSatellite::find(std::string_view code) const {
  for (const ObsValue& v : values) {
    if (v.code.size() != code.size()) continue;
    std::size_t i = 0;
    while (i < code.size() && v.code[i] == code[i]) ++i;
    if (i == code.size()) return &v;
  }
  return nullptr;
}

const ObsValue* select_observation(const ObsSatellite& sat, std::initializer_list<const char*> codes) {
  for (const char* c : codes) {
    if (const ObsValue* v = sat.find(c)) return v;
  }
  return nullptr;
}

namespace {

std::string label_of(const std::string& line) { return trim_right(column(line, 60, 20)); }

struct EpochLine {
  bool has_time = false;
  CalendarTime time;
  int flag = 0;
  int count = 0;
  double clock_s = 0.0;
};

// Where the fields of an epoch record stand (0-based columns):
//   RINEX 2: (1X,I2.2,4(1X,I2),F11.7,2X,I1,I3,12(A1,I2),F12.9)
//   RINEX 3: (A1,1X,I4,4(1X,I2.2),F11.7,2X,I1,I3,6X,F15.12)
struct EpochColumns {
  char lead;               ///< the record's first character
  std::size_t min_length;  ///< shorter lines are no epoch record
  std::size_t flag, count;
  std::size_t time, time_width;  ///< the whole date and time, blank in a flag 2-5 event without time
  CalendarColumns calendar;      ///< its fields: I2 but the year, F11.7 seconds
  std::size_t clock, clock_width;
};
constexpr EpochColumns kEpochV2{' ', 32, 28, 29, 0, 26, {1, 2, 4, 7, 10, 13, 15, 11, true, false}, 68, 12};
constexpr EpochColumns kEpochV3{'>', 1, 31, 32, 2, 27, {2, 4, 7, 10, 13, 16, 18, 11, false, false}, 41, 15};

std::optional<EpochLine> parse_epoch(const std::string& l, const EpochColumns& c) {
  if (l.size() < c.min_length || l[0] != c.lead) return std::nullopt;
  EpochLine e;
  const auto flag = parse_int(column(l, c.flag, 1));
  const auto count = parse_int(column(l, c.count, 3));
  if (!flag || *flag < 0 || *flag > 6 || !count || *count < 0) return std::nullopt;
  e.flag = *flag;
  e.count = *count;
  if (!is_blank(column(l, c.time, c.time_width))) {
    const auto time = parse_calendar(l, c.calendar);
    if (!time || !is_valid_calendar(*time)) return std::nullopt;
    e.time = *time;
    e.has_time = true;
  } else if (e.flag < 2) {
    return std::nullopt;
  }
  if (!is_blank(column(l, c.clock, c.clock_width))) {
    const auto clk = parse_real(column(l, c.clock, c.clock_width));
    if (!clk) return std::nullopt;
    e.clock_s = *clk;
  }
  return e;
}

bool known_system(char c) { return c == 'G' || c == 'R' || c == 'E' || c == 'C' || c == 'J' || c == 'S' || c == 'I'; }

class Parser {
 public:
  Parser(std::istream& in, const std::string& name, ObsFile& out, const ObsEpochSink& sink)
      : lines_(in), name_(name), out_(out), sink_(sink) {}

  void run() {
    read_header();
    if (out_.header.version == 0.0) return;
    body();
  }

 private:
  void error(long line, const std::string& msg) { out_.errors.push_back(ParseError{name_, line, msg}); }

  void header_line(const std::string& line) {
    ObsHeader& h = out_.header;
    const std::string label = label_of(line);
    if (label == "COMMENT") {
      h.comments.push_back(trim_right(column(line, 0, 60)));
    } else if (label == "MARKER NAME") {
      h.marker_name = trim_right(column(line, 0, 60));
    } else if (label == "REC # / TYPE / VERS") {
      h.receiver_type = trim_right(column(line, 20, 20));
    } else if (label == "APPROX POSITION XYZ") {
      const auto x = parse_real(column(line, 0, 14));
      const auto y = parse_real(column(line, 14, 14));
      const auto z = parse_real(column(line, 28, 14));
      if (x && y && z) {
        h.approx_position_ecef_m = Eigen::Vector3d(*x, *y, *z);
        h.has_approx_position = true;
      } else {
        error(lines_.line_no(), "APPROX POSITION XYZ is not three numbers; no approximate position");
      }
    } else if (label == "INTERVAL") {
      if (const auto v = parse_real(column(line, 0, 10))) h.interval_s = *v;
    } else if (label == "TIME OF FIRST OBS") {
      const std::string ts = trim_right(column(line, 48, 3));
      if (!is_blank(ts)) h.time_system = ts.substr(ts.find_first_not_of(' '));
    } else if (label == "LEAP SECONDS") {
      if (const auto v = parse_int(column(line, 0, 6))) leap_s_ = *v;
    } else if (label == "SIGNAL STRENGTH UNIT") {
      h.signal_strength_unit = trim_right(column(line, 0, 20));
    } else if (label == "# / TYPES OF OBSERV") {
      // (I6, 9(4X,A2)), continuation lines with a blank count.
      if (const auto n = parse_int(column(line, 0, 6))) {
        v2_types_.clear();
        v2_expected_ = *n;
      }
      for (int k = 0; k < 9 && static_cast<int>(v2_types_.size()) < v2_expected_; ++k) {
        const std::string t = column(line, 10 + 6 * k, 2);
        if (is_blank(t)) break;
        v2_types_.push_back(t);
      }
      for (char s : std::string("GRESJCI")) h.obs_types[s] = v2_types_;
    } else if (label == "SYS / # / OBS TYPES") {
      // (A1, 2X, I3, 13(1X,A3)), continuation lines with a blank system.
      const char s = line.empty() ? ' ' : line[0];
      if (s != ' ') {
        v3_system_ = s;
        h.obs_types[s].clear();
        v3_expected_ = parse_int(column(line, 3, 3)).value_or(0);
      }
      std::vector<std::string>& types = h.obs_types[v3_system_];
      for (int k = 0; k < 13 && static_cast<int>(types.size()) < v3_expected_; ++k) {
        const std::string t = column(line, 7 + 4 * k, 3);
        if (is_blank(t)) break;
        types.push_back(t);
        if (known_system(v3_system_) && parse_obs_code(v3_system_, t).kind == ObsCode::Kind::kInvalid) {
          ++out_.counters.unknown_codes;
          error(lines_.line_no(), std::string("observation code '") + t + "' is no code of system " + v3_system_ +
                                      "; its values are read but never used");
        }
      }
    }
  }

  void read_header() {
    std::string line;
    bool first = true;
    while (lines_.next(line)) {
      const std::string label = label_of(line);
      if (first) {
        first = false;
        if (label != "RINEX VERSION / TYPE") {
          error(lines_.line_no(), "first line is not RINEX VERSION / TYPE; not a RINEX file");
          return;
        }
        const auto v = parse_real(column(line, 0, 9));
        if (!v || *v < 2.0 || *v >= 4.0) {
          error(lines_.line_no(), "unsupported RINEX version '" + column(line, 0, 9) + "'");
          return;
        }
        if (column(line, 20, 1) != "O") {
          error(lines_.line_no(), "not an observation file (type '" + column(line, 20, 1) + "')");
          return;
        }
        version_ = *v;
        const std::string sys = column(line, 40, 1);
        out_.header.file_system = (sys.empty() || sys == " ") ? 'G' : sys[0];
        continue;
      }
      if (label == "END OF HEADER") {
        out_.header.version = version_;
        if (out_.header.time_system == "BDT") time_offset_s_ = -kBdtMinusGpst_s;
        if (out_.header.time_system == "GLO") {
          if (leap_s_ < 0) error(lines_.line_no(), "GLONASS time system without LEAP SECONDS; epochs taken as UTC+0");
          time_offset_s_ = leap_s_ > 0 ? leap_s_ : 0;
        }
        return;
      }
      header_line(line);
    }
    error(lines_.line_no(), "file ends inside the header (no END OF HEADER)");
  }

  GpsTime epoch_time(const CalendarTime& c) const { return add_seconds(gps_time_from_calendar(c), time_offset_s_); }

  bool parse_sat_id(const std::string& id, char& sys, int& prn) const {
    if (id.size() < 3) return false;
    sys = id[0] == ' ' ? (out_.header.file_system == 'M' ? 'G' : out_.header.file_system) : id[0];
    const auto p = parse_int(id.substr(1, 2));
    if (!known_system(sys) || !p || *p <= 0) return false;
    prn = *p;
    return true;
  }

  // One 16-character observation field (F14.3, I1, I1).
  void add_field(ObsSatellite& sat, const std::string& code, std::string_view field, long line) {
    const std::string_view v = column_view(field, 0, 14);
    if (is_blank(v)) return;
    const auto value = parse_real(v);
    if (!value) {
      error(line, "observation " + code + " of " + sat.system + std::to_string(sat.prn) + " is not a number ('" +
                      std::string(v) + "'); value dropped");
      return;
    }
    // RINEX 3.04 5.3: LLI bits 0-2 (0-7), SSI 1-9 (0 or blank: unknown).
    const std::optional<int> lli = flag_digit(column_view(field, 14, 1), 7);
    const std::optional<int> ssi = flag_digit(column_view(field, 15, 1), 9);
    if (!lli || !ssi) {
      ++(lli ? out_.counters.bad_ssi : out_.counters.bad_lli);
      error(line, std::string(lli ? "signal strength indicator '" : "loss-of-lock indicator '") +
                      std::string(column_view(field, lli ? 15 : 14, 1)) + "' of " + code + " of " + sat.system +
                      std::to_string(sat.prn) + " is not a RINEX flag; value dropped");
      return;
    }
    ObsValue& o = sat.values.emplace_back();
    o.code = code;
    o.value = *value;
    o.lli = *lli;
    o.ssi = *ssi;
  }

  // A one-character flag: blank is 0, else a digit from 0 to max; nullopt when neither.
  static std::optional<int> flag_digit(std::string_view c, int max) {
    if (is_blank(c)) return 0;
    if (c.size() != 1 || c[0] < '0' || c[0] > '0' + max) return std::nullopt;
    return c[0] - '0';
  }

  void event_records(const EpochLine& e, long line, int n) {
    ObsEvent ev;
    ev.flag = e.flag;
    ev.has_time = e.has_time;
    if (e.has_time) ev.time = epoch_time(e.time);
    ev.line = line;
    std::string l;
    for (int i = 0; i < n; ++i) {
      if (!lines_.next(l)) {
        error(line, "file ends inside the event record (" + std::to_string(i) + " of " + std::to_string(n) +
                        " special records)");
        break;
      }
      ev.records.push_back(l);
      if (e.flag == 4) header_line(l);
    }
    out_.events.push_back(ev);
  }

  // How the satellites of an epoch record were read.
  enum class Satellites { kComplete, kCut, kListCut };

  // The epoch records and what follows each: events, the satellites'
  // observations (laid out differently in RINEX 2 and 3), cycle slips.
  void body() {
    const bool v3 = out_.header.version >= 3.0;
    std::string line;
    bool resyncing = false;
    while (lines_.next(line)) {
      if (trim_right(line).empty()) continue;
      const long line_no = lines_.line_no();
      const auto e = parse_epoch(line, v3 ? kEpochV3 : kEpochV2);
      if (!e) {
        if (!v3 && label_of(line) == "COMMENT") {
          out_.comments_in_body.push_back(trim_right(column(line, 0, 60)));
          continue;
        }
        if (!resyncing) error(line_no, not_an_epoch(v3, line));
        resyncing = true;
        continue;
      }
      resyncing = false;
      if (e->flag >= 2 && e->flag <= 5) {
        event_records(*e, line_no, e->count);
        continue;
      }
      ObsEpoch ep;
      ep.satellites.reserve(static_cast<std::size_t>(std::max(e->count, 0)));
      ep.flag = e->flag;
      ep.receiver_clock_reset = e->flag == 1;
      ep.receiver_clock_s = e->clock_s;
      ep.line = line_no;
      if (e->has_time) ep.time = epoch_time(e->time);
      ObsEvent slips;
      const Satellites read = v3 ? satellites_v3(*e, ep, slips) : satellites_v2(line, *e, line_no, ep, slips);
      if (read == Satellites::kListCut) {
        error(line_no, "file ends inside the satellite list of the epoch; epoch dropped");
        return;
      }
      if (read == Satellites::kCut) {
        error(line_no, "epoch record declares " + std::to_string(e->count) + " satellites but " +
                           (v3 ? "the file has fewer before the next record" : "its observations end early") +
                           "; epoch dropped");
        continue;
      }
      if (e->flag == 6) {
        add_slip_event(std::move(slips), e->has_time, ep.time, line_no);
        continue;
      }
      sink_(out_.header, std::move(ep));
    }
  }

  static const char* not_an_epoch(bool v3, const std::string& line) {
    if (!v3) return "not an epoch record; skipping to the next epoch record";
    return line.empty() || line[0] != '>' ? "not an epoch record; skipping to the next '>'"
                                          : "bad epoch record; skipping to the next '>'";
  }

  // The next line of an epoch's satellites, into sat_line_. False when the
  // file ends or is cut inside it, or when an epoch record starts there (it
  // is given back for the next epoch).
  bool next_satellite_line(bool v3) {
    std::string& ol = sat_line_;
    if (!lines_.next(ol)) return false;
    if (v3 ? !ol.empty() && ol[0] == '>' : parse_epoch(ol, kEpochV2).has_value()) {
      lines_.push_back(ol);
      return false;
    }
    return !lines_.unterminated();
  }

  // RINEX 2: the satellite list of the epoch line, then per satellite
  // (nt + 4) / 5 lines of five observations in the order of # / TYPES OF OBSERV.
  Satellites satellites_v2(const std::string& epoch_line, const EpochLine& e, long line_no, ObsEpoch& ep,
                           ObsEvent& slips) {
    std::vector<std::string> ids;
    if (!satellite_list_v2(epoch_line, e.count, ids)) return Satellites::kListCut;
    const std::vector<std::string>& types = out_.header.obs_types['G'];
    const int nt = static_cast<int>(types.size());
    const int lines_per_sat = nt == 0 ? 0 : (nt + 4) / 5;
    for (const std::string& id : ids) {
      ObsSatellite sat;
      const bool id_ok = parse_sat_id(id, sat.system, sat.prn);
      if (!id_ok) error(line_no, "bad satellite identifier '" + id + "'; its observations dropped");
      for (int li = 0; li < lines_per_sat; ++li) {
        if (!next_satellite_line(false)) return Satellites::kCut;
        const std::string& ol = sat_line_;
        if (e.flag == 6) slips.records.push_back(ol);
        for (int k = 0; k < 5 && li * 5 + k < nt; ++k) {
          if (id_ok)
            add_field(sat, types[static_cast<std::size_t>(li * 5 + k)], column_view(ol, 16 * k, 16), lines_.line_no());
        }
      }
      if (id_ok) ep.satellites.push_back(sat);
    }
    return Satellites::kComplete;
  }

  // A flag 6 record (cycle slips): kept as an event with its lines.
  void add_slip_event(ObsEvent slips, bool has_time, const GpsTime& time, long line_no) {
    slips.flag = 6;
    slips.has_time = has_time;
    slips.time = time;
    slips.line = line_no;
    out_.events.push_back(std::move(slips));
  }

  // A RINEX 2 epoch's satellite list: 12 per line from column 33, continuation
  // lines carry the rest. False when the file ends inside it.
  bool satellite_list_v2(const std::string& epoch_line, int count, std::vector<std::string>& ids) {
    std::string list_line = epoch_line;
    while (true) {
      for (int k = 0; k < 12 && static_cast<int>(ids.size()) < count; ++k)
        ids.push_back(column(list_line, 32 + 3 * k, 3));
      if (static_cast<int>(ids.size()) >= count) return true;
      if (!lines_.next(list_line)) return false;
    }
  }

  // RINEX 3: one line per satellite, its identifier and then the
  // observations in the order of its system's SYS / # / OBS TYPES.
  Satellites satellites_v3(const EpochLine& e, ObsEpoch& ep, ObsEvent& slips) {
    for (int i = 0; i < e.count; ++i) {
      if (!next_satellite_line(true)) return Satellites::kCut;
      const std::string& ol = sat_line_;
      if (e.flag == 6) {
        slips.records.push_back(ol);
        continue;
      }
      ObsSatellite sat;
      if (!parse_sat_id(column(ol, 0, 3), sat.system, sat.prn)) {
        error(lines_.line_no(), "bad satellite identifier '" + column(ol, 0, 3) + "'; line dropped");
        continue;
      }
      const auto it = out_.header.obs_types.find(sat.system);
      if (it == out_.header.obs_types.end()) {
        error(lines_.line_no(), std::string("system ") + sat.system + " has no SYS / # / OBS TYPES; line dropped");
        continue;
      }
      const std::vector<std::string>& types = it->second;
      sat.values.reserve(types.size());
      for (std::size_t k = 0; k < types.size(); ++k)
        add_field(sat, types[k], column_view(ol, 3 + 16 * k, 16), lines_.line_no());
      ep.satellites.push_back(std::move(sat));
    }
    return Satellites::kComplete;
  }

  LineReader lines_;
  std::string name_;
  ObsFile& out_;
  const ObsEpochSink& sink_;
  std::string sat_line_;  ///< reused for the satellite lines of an epoch
  double version_ = 0.0;
  std::vector<std::string> v2_types_;
  int v2_expected_ = 0;
  char v3_system_ = 'G';
  int v3_expected_ = 0;
  int leap_s_ = -1;
  double time_offset_s_ = 0.0;
};

}  // namespace

ObsFile stream_rinex_obs(std::istream& in, const std::string& file_name, const ObsEpochSink& sink) {
  ObsFile out;
  Parser(in, file_name, out, sink).run();
  return out;
}

ObsFile stream_rinex_obs(const std::string& path, const ObsEpochSink& sink) {
  return parse_opened_file<ObsFile>(path, [&](std::istream& in) { return stream_rinex_obs(in, path, sink); });
}

ObsFile parse_rinex_obs(std::istream& in, const std::string& file_name) {
  std::vector<ObsEpoch> epochs;
  ObsFile out =
      stream_rinex_obs(in, file_name, [&epochs](const ObsHeader&, ObsEpoch&& e) { epochs.push_back(std::move(e)); });
  out.epochs = std::move(epochs);
  return out;
}

ObsFile read_rinex_obs(const std::string& path) {
  std::vector<ObsEpoch> epochs;
  ObsFile out = stream_rinex_obs(path, [&epochs](const ObsHeader&, ObsEpoch&& e) { epochs.push_back(std::move(e)); });
  out.epochs = std::move(epochs);
  return out;
}

}  // namespace wns::gnss

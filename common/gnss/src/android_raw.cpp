#include "wns/gnss/android_raw.hpp"
#include "wns/nav/constants.hpp"
#include "wns/nav/time_constants.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <utility>

namespace wns::gnss {

namespace {

constexpr double kGpsL1_hz = 1575.42e6;
constexpr double kL1Tolerance_hz = 1.0e6;  // L1 C/A is 1575.42 MHz; L5 (1176.45) and others are far outside
constexpr std::int64_t kWeek_ns = nav::kNanosecondsPerWeek;

std::string trim(const std::string& s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = s.find(',', start);
    out.push_back(trim(s.substr(start, c == std::string::npos ? std::string::npos : c - start)));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

/// floor(a / b) for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b) != 0 && a < 0) --q;
  return q;
}

// Column indices of the fields used, by name.
struct Columns {
  std::size_t count = 0;
  int time_nanos = -1, time_offset = -1, full_bias = -1, bias = -1, discontinuity = -1, svid = -1, state = -1,
      sv_time = -1, sv_time_unc = -1, cn0 = -1, prr = -1, carrier_freq = -1, constellation = -1, adr_state = -1,
      adr = -1;
};

/// The column map of a Raw header ("Raw" first); empty missing when every required column is there.
Columns map_columns(const std::vector<std::string>& names, std::string& missing) {
  Columns c;
  c.count = names.size();
  auto find = [&](const char* name) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    return -1;
  };
  c.time_nanos = find("TimeNanos");
  c.time_offset = find("TimeOffsetNanos");
  c.full_bias = find("FullBiasNanos");
  c.bias = find("BiasNanos");
  c.discontinuity = find("HardwareClockDiscontinuityCount");
  c.svid = find("Svid");
  c.state = find("State");
  c.sv_time = find("ReceivedSvTimeNanos");
  c.sv_time_unc = find("ReceivedSvTimeUncertaintyNanos");
  c.cn0 = find("Cn0DbHz");
  c.prr = find("PseudorangeRateMetersPerSecond");
  c.carrier_freq = find("CarrierFrequencyHz");  // optional: absent in v1.4 logs of this era
  c.constellation = find("ConstellationType");
  c.adr_state = find("AccumulatedDeltaRangeState");  // optional: the carrier phase
  c.adr = find("AccumulatedDeltaRangeMeters");
  const std::pair<const char*, int> required[] = {{"TimeNanos", c.time_nanos},
                                                  {"TimeOffsetNanos", c.time_offset},
                                                  {"FullBiasNanos", c.full_bias},
                                                  {"BiasNanos", c.bias},
                                                  {"HardwareClockDiscontinuityCount", c.discontinuity},
                                                  {"Svid", c.svid},
                                                  {"State", c.state},
                                                  {"ReceivedSvTimeNanos", c.sv_time},
                                                  {"ReceivedSvTimeUncertaintyNanos", c.sv_time_unc},
                                                  {"Cn0DbHz", c.cn0},
                                                  {"PseudorangeRateMetersPerSecond", c.prr},
                                                  {"ConstellationType", c.constellation}};
  missing.clear();
  for (const auto& r : required) {
    if (r.second < 0) missing += (missing.empty() ? "" : ", ") + std::string(r.first);
  }
  return c;
}

bool to_int64(const std::string& s, std::int64_t& v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size()) return false;
  v = static_cast<std::int64_t>(x);
  return true;
}

bool to_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

bool to_int(const std::string& s, int& v) {
  std::int64_t x = 0;
  if (!to_int64(s, x) || x < -2147483647LL || x > 2147483647LL) return false;
  v = static_cast<int>(x);
  return true;
}

/// Parses the used fields of a Raw record; false with the reason in error.
bool parse_raw(const std::vector<std::string>& f, const Columns& c, long line, AndroidRaw& r, std::string& error) {
  if (f.size() != c.count) {
    error = "Raw record has " + std::to_string(f.size()) + " fields, the Raw header has " + std::to_string(c.count) +
            "; record dropped";
    return false;
  }
  r = AndroidRaw{};
  r.line = line;
  auto bad = [&](const char* name, int col) {
    error = std::string("Raw field ") + name + " '" + f[static_cast<std::size_t>(col)] +
            "' is not a number (or empty where required); record dropped";
    return false;
  };
  auto field = [&](int col) -> const std::string& { return f[static_cast<std::size_t>(col)]; };
  // Required fields.
  if (!to_int64(field(c.time_nanos), r.time_nanos)) return bad("TimeNanos", c.time_nanos);
  if (!to_double(field(c.time_offset), r.time_offset_nanos)) return bad("TimeOffsetNanos", c.time_offset);
  if (!to_int(field(c.discontinuity), r.clock_discontinuity_count))
    return bad("HardwareClockDiscontinuityCount", c.discontinuity);
  if (!to_int(field(c.svid), r.svid)) return bad("Svid", c.svid);
  if (!to_int(field(c.state), r.state)) return bad("State", c.state);
  if (!to_int64(field(c.sv_time), r.received_sv_time_nanos)) return bad("ReceivedSvTimeNanos", c.sv_time);
  if (!to_double(field(c.sv_time_unc), r.received_sv_time_uncertainty_nanos))
    return bad("ReceivedSvTimeUncertaintyNanos", c.sv_time_unc);
  if (!to_int(field(c.constellation), r.constellation)) return bad("ConstellationType", c.constellation);
  // Optional fields: empty means "not available", anything else must be a number.
  auto optional_double = [&](int col, bool& has, double& v) {
    if (col < 0 || field(col).empty()) return true;
    has = to_double(field(col), v);
    return has;
  };
  if (!field(c.full_bias).empty()) {
    if (!to_int64(field(c.full_bias), r.full_bias_nanos)) return bad("FullBiasNanos", c.full_bias);
    r.has_full_bias = true;
  }
  if (!optional_double(c.bias, r.has_bias, r.bias_nanos)) return bad("BiasNanos", c.bias);
  if (!optional_double(c.cn0, r.has_cn0, r.cn0_dbhz)) return bad("Cn0DbHz", c.cn0);
  if (!optional_double(c.prr, r.has_pseudorange_rate, r.pseudorange_rate_mps))
    return bad("PseudorangeRateMetersPerSecond", c.prr);
  if (!optional_double(c.carrier_freq, r.has_carrier_frequency, r.carrier_frequency_hz))
    return bad("CarrierFrequencyHz", c.carrier_freq);
  if (c.adr_state >= 0 && !field(c.adr_state).empty() && !to_int(field(c.adr_state), r.adr_state))
    return bad("AccumulatedDeltaRangeState", c.adr_state);
  if (!optional_double(c.adr, r.has_adr, r.adr_m)) return bad("AccumulatedDeltaRangeMeters", c.adr);
  return true;
}

bool same_clock(const AndroidRaw& a, const AndroidRaw& b) {
  return a.full_bias_nanos == b.full_bias_nanos && a.has_bias == b.has_bias && a.bias_nanos == b.bias_nanos;
}

// The epoch being assembled: all Raw records with one TimeNanos.
struct OpenEpoch {
  bool open = false;
  std::int64_t time_nanos = 0;
  bool has_clock = false;  // reference clock fields taken from the first record with a usable FullBiasNanos
  AndroidRaw clock;
  int clock_discontinuity_count = 0;  // HardwareClockDiscontinuityCount of the epoch's first record
  ObsEpoch epoch;
};

}  // namespace

const std::vector<std::string>& android_raw_v14_columns() {
  // GnssLogger 1.4 (the "# Raw," header of the 2016 demo logs of gps-measurement-tools).
  static const std::vector<std::string> k = {"Raw",
                                             "ElapsedRealtimeMillis",
                                             "TimeNanos",
                                             "LeapSecond",
                                             "TimeUncertaintyNanos",
                                             "FullBiasNanos",
                                             "BiasNanos",
                                             "BiasUncertaintyNanos",
                                             "DriftNanosPerSecond",
                                             "DriftUncertaintyNanosPerSecond",
                                             "HardwareClockDiscontinuityCount",
                                             "Svid",
                                             "TimeOffsetNanos",
                                             "State",
                                             "ReceivedSvTimeNanos",
                                             "ReceivedSvTimeUncertaintyNanos",
                                             "Cn0DbHz",
                                             "PseudorangeRateMetersPerSecond",
                                             "PseudorangeRateUncertaintyMetersPerSecond",
                                             "AccumulatedDeltaRangeState",
                                             "AccumulatedDeltaRangeMeters",
                                             "AccumulatedDeltaRangeUncertaintyMeters",
                                             "CarrierFrequencyHz",
                                             "CarrierCycles",
                                             "CarrierPhase",
                                             "CarrierPhaseUncertainty",
                                             "MultipathIndicator",
                                             "SnrInDb",
                                             "ConstellationType"};
  return k;
}

AndroidPseudorange android_pseudorange(const AndroidRaw& raw) {
  AndroidPseudorange p;
  if (!raw.has_full_bias || raw.full_bias_nanos >= 0) return p;
  // (1)-(3) in integer ns: GPS time of reception (without the fractional
  // BiasNanos and TimeOffsetNanos) and its week.
  // Values whose difference does not fit in 64 bits are no clock reading: no pseudorange.
  std::int64_t t_rx_total_ns = 0;
  if (__builtin_sub_overflow(raw.time_nanos, raw.full_bias_nanos, &t_rx_total_ns)) return p;
  const std::int64_t week = floor_div(t_rx_total_ns, kWeek_ns);
  // A reception time that is not a GPS time (week outside [0, 9999]), or a BiasNanos of a second or more (it is
  // the sub-nanosecond part of the clock's bias, FullBiasNanos the rest), gives no pseudorange.
  const double bias_ns = raw.has_bias ? raw.bias_nanos : 0.0;
  if (week < 0 || week > 9999 || !(std::abs(bias_ns) < 1e9)) return p;
  const std::int64_t t_rx_tow_ns = t_rx_total_ns - week * kWeek_ns;
  // (4) travel time; a reception just after the week's start and a
  // transmission just before it differ by about one week (gps-measurement-tools
  // CheckGpsWeekRollover).
  std::int64_t dt_ns = 0;
  if (__builtin_sub_overflow(t_rx_tow_ns, raw.received_sv_time_nanos, &dt_ns)) return p;
  if (dt_ns > kWeek_ns / 2) {
    dt_ns -= kWeek_ns;
    p.week_rollover = true;
  } else if (dt_ns < -kWeek_ns / 2) {
    dt_ns += kWeek_ns;
    p.week_rollover = true;
  }
  p.pseudorange_m = (static_cast<double>(dt_ns) + raw.time_offset_nanos - bias_ns) * 1e-9 * nav::kSpeedOfLight_mps;
  p.reception = add_seconds(GpsTime{static_cast<int>(week), static_cast<double>(t_rx_tow_ns) * 1e-9}, -bias_ns * 1e-9);
  p.ok = true;
  return p;
}

namespace {

/// The first validity check a record fails, counted; false when it passes every one.
bool fails_validity(const AndroidRaw& r, const AndroidRawOptions& options, AndroidDecodeCounters& n) {
  const auto counted = [](long& counter) {
    ++counter;
    return true;
  };
  if (r.constellation != kAndroidConstellationGps) return counted(n.skipped_constellation);
  if (r.has_carrier_frequency && std::abs(r.carrier_frequency_hz - kGpsL1_hz) > kL1Tolerance_hz)
    return counted(n.skipped_not_l1);
  if (!r.has_full_bias || r.full_bias_nanos >= 0) return counted(n.dropped_no_full_bias);
  if (!(r.state & kAndroidStateCodeLock)) return counted(n.dropped_no_code_lock);
  if (!(r.state & kAndroidStateTowDecoded)) return counted(n.dropped_tow_not_decoded);
  if (!(r.received_sv_time_uncertainty_nanos <= options.max_sv_time_uncertainty_ns))
    return counted(n.dropped_sv_time_uncertainty);
  if (!r.has_cn0) return counted(n.dropped_no_cn0);
  return false;
}

/// The observation of an accepted record: code, Doppler where it has a pseudorange rate, C/N0.
ObsSatellite observation_of(const AndroidRaw& r, const AndroidPseudorange& p) {
  ObsSatellite sat;
  sat.system = 'G';
  sat.prn = r.svid;
  sat.values.push_back(ObsValue{"C1C", p.pseudorange_m, 0, 0});
  if (r.has_pseudorange_rate) {
    // Doppler D = -prr / lambda (white paper 2.4; RINEX sign: positive when approaching).
    const double f_hz = r.has_carrier_frequency ? r.carrier_frequency_hz : kGpsL1_hz;
    sat.values.push_back(ObsValue{"D1C", -r.pseudorange_rate_mps * f_hz / nav::kSpeedOfLight_mps, 0, 0});
  }
  sat.values.push_back(ObsValue{"S1C", r.cn0_dbhz, 0, 0});
  if ((r.adr_state & kAndroidAdrValid) && r.has_adr && r.adr_m != 0.0) {
    // The carrier phase in cycles, with a RINEX loss-of-lock indicator: bit 0 at a reset or a slip,
    // bit 1 while a reported half-cycle ambiguity is not resolved.
    const double f_hz = r.has_carrier_frequency ? r.carrier_frequency_hz : kGpsL1_hz;
    int lli = (r.adr_state & (kAndroidAdrReset | kAndroidAdrCycleSlip)) ? 1 : 0;
    if ((r.adr_state & kAndroidAdrHalfCycleReported) && !(r.adr_state & kAndroidAdrHalfCycleResolved)) lli |= 2;
    sat.values.push_back(ObsValue{"L1C", r.adr_m * f_hz / nav::kSpeedOfLight_mps, lli, 0});
  }
  return sat;
}

/// A GnssLogger text log line by line: "# Raw," headers, Raw records grouped into epochs by TimeNanos.
class AndroidLogParser {
 public:
  AndroidLogParser(const std::string& name, const AndroidRawOptions& options) : name_(name), options_(options) {
    log_.obs.header.version = 3.04;
    log_.obs.header.file_system = 'G';
    log_.obs.header.receiver_type = "Android GnssLogger (Raw records)";
    log_.obs.header.signal_strength_unit = "DBHZ";
    log_.obs.header.obs_types['G'] = {"C1C", "D1C", "S1C"};
  }

  void line(const std::string& text, long line_no) {
    ++log_.counters.lines;
    const std::string line = trim(text);
    if (line.empty()) return;
    if (line[0] == '#') return comment(line, line_no);
    const std::vector<std::string> f = split_commas(line);
    if (f[0] != "Raw") {
      ++log_.counters.skipped_records[f[0]];
      return;
    }
    record(f, line_no);
  }

  AndroidLog finish() {
    flush();
    return std::move(log_);
  }

 private:
  void error(long line, const std::string& msg) { log_.errors.push_back(ParseError{name_, line, msg}); }

  void comment(const std::string& line, long line_no) {
    ++log_.counters.comment_lines;
    const std::string body = trim(line.substr(1));
    if (body.rfind("Raw,", 0) != 0) return;
    cols_ = map_columns(split_commas(body), missing_);
    have_header_ = true;
    header_ok_ = missing_.empty();
    if (!header_ok_)
      error(line_no, "Raw header lacks column(s) " + missing_ + "; Raw records up to the next Raw header dropped");
  }

  void record(const std::vector<std::string>& f, long line_no) {
    AndroidDecodeCounters& n = log_.counters;
    if (!have_header_) {
      // No header in the log (so far): the v1.4 column order.
      cols_ = map_columns(android_raw_v14_columns(), missing_);
      have_header_ = true;
      header_ok_ = true;
    }
    if (!header_ok_) {
      ++n.raw_without_header_columns;
      return;
    }
    AndroidRaw r;
    std::string why;
    if (!parse_raw(f, cols_, line_no, r, why)) {
      ++n.malformed_lines;
      return error(line_no, why);
    }
    ++n.raw_records;
    if ((!cur_.open || r.time_nanos != cur_.time_nanos) && !open_epoch(r, line_no)) return;
    if (fails_validity(r, options_, n)) return;
    add(r);
  }

  /// Epoch grouping: consecutive records with one TimeNanos. False when the record's epoch is out of order.
  bool open_epoch(const AndroidRaw& r, long line_no) {
    flush();
    if (have_last_ && r.time_nanos <= last_time_nanos_) {
      ++log_.counters.dropped_epoch_out_of_order;
      error(line_no, "TimeNanos " + std::to_string(r.time_nanos) + " not after the previous epoch's " +
                         std::to_string(last_time_nanos_) + "; measurement dropped");
      return false;
    }
    cur_.open = true;
    cur_.time_nanos = r.time_nanos;
    cur_.epoch.line = line_no;
    cur_.clock_discontinuity_count = r.clock_discontinuity_count;
    if (have_last_discontinuity_ && r.clock_discontinuity_count != last_discontinuity_)
      ++log_.counters.clock_discontinuities;
    have_last_discontinuity_ = true;
    last_discontinuity_ = r.clock_discontinuity_count;
    return true;
  }

  /// A valid record into the open epoch, unless its clock, range or satellite rules it out (counted).
  void add(const AndroidRaw& r) {
    AndroidDecodeCounters& n = log_.counters;
    if (!cur_.has_clock) {
      cur_.has_clock = true;
      cur_.clock = r;
    } else if (!same_clock(r, cur_.clock)) {
      ++n.dropped_clock_mismatch;
      return;
    }
    const AndroidPseudorange p = android_pseudorange(r);
    const double travel_s = p.pseudorange_m / nav::kSpeedOfLight_mps;
    if (!p.ok || !(travel_s > 0.0 && travel_s < options_.max_travel_time_s)) {
      ++n.dropped_implausible_range;
      return;
    }
    for (const ObsSatellite& s : cur_.epoch.satellites) {
      if (s.prn == r.svid) {
        ++n.dropped_duplicate;
        return;
      }
    }
    if (!r.has_bias) ++n.bias_nanos_missing;
    if (p.week_rollover) ++n.week_rollovers;
    if (cur_.epoch.satellites.empty()) cur_.epoch.time = p.reception;
    cur_.epoch.satellites.push_back(observation_of(r, p));
    ++n.measurements_used;
  }

  void flush() {
    if (!cur_.open) return;
    if (!cur_.epoch.satellites.empty()) {
      // Against the previous epoch written out: an epoch with no usable record in between does not hide a reset.
      cur_.epoch.receiver_clock_reset = have_output_ && cur_.clock_discontinuity_count != last_output_discontinuity_;
      have_output_ = true;
      last_output_discontinuity_ = cur_.clock_discontinuity_count;
      log_.obs.epochs.push_back(std::move(cur_.epoch));
      ++log_.counters.epochs;
    }
    have_last_ = true;
    last_time_nanos_ = cur_.time_nanos;
    cur_ = OpenEpoch{};
  }

  std::string name_;
  AndroidRawOptions options_;
  AndroidLog log_;
  bool have_header_ = false;  ///< a "# Raw," header has been read
  bool header_ok_ = false;    ///< ... and it has every required column
  Columns cols_;
  std::string missing_;
  OpenEpoch cur_;
  bool have_last_ = false;
  std::int64_t last_time_nanos_ = 0;
  bool have_last_discontinuity_ = false;
  int last_discontinuity_ = 0;
  bool have_output_ = false;  ///< an epoch has been written out
  int last_output_discontinuity_ = 0;
};

}  // namespace

AndroidLog parse_android_log(std::istream& in, const std::string& name, const AndroidRawOptions& options) {
  AndroidLogParser parser(name, options);
  std::string text;
  long line_no = 0;
  while (std::getline(in, text)) parser.line(text, ++line_no);
  return parser.finish();
}

AndroidLog read_android_log(const std::string& path, const AndroidRawOptions& options) {
  std::ifstream in(path);
  if (!in) {
    AndroidLog log;
    log.errors.push_back(ParseError{path, 0, "cannot open the file"});
    return log;
  }
  return parse_android_log(in, path, options);
}

}  // namespace wns::gnss

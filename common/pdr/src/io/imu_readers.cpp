#include "wns/pdr/io/imu_readers.hpp"

#include "wns/gnss/gnss_time.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace wns::pdr::io {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool is_delimiter(char c) { return c == ',' || c == ';'; }
bool is_separator(char c) { return is_space(c) || is_delimiter(c); }

/// Splits a line into numbers: fields separated by one comma or semicolon
/// (spaces around it allowed) or by spaces and tabs. Returns why not (a
/// field that is not a number, or an empty one), or "" when every field is.
std::string parse_numbers(const std::string& line, std::vector<double>& out) {
  out.clear();
  const char* p = line.c_str();
  bool field_due = false;  // after a delimiter: a field must come
  while (true) {
    while (*p && is_space(*p)) ++p;
    if (!*p) break;
    if (is_delimiter(*p)) {
      if (out.empty() || field_due) return "field " + std::to_string(out.size() + 1) + " is empty";
      field_due = true;
      ++p;
      continue;
    }
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || (*end && !is_separator(*end)) || errno == ERANGE) {
      const char* q = p;
      while (*q && !is_separator(*q)) ++q;
      return "field '" + std::string(p, q) + "' is not a number";
    }
    out.push_back(v);
    field_due = false;
    p = end;
  }
  if (field_due) return "field " + std::to_string(out.size() + 1) + " is empty";
  return "";
}

bool is_blank(const std::string& line) {
  for (char c : line)
    if (!is_separator(c)) return false;
  return true;
}

/// Spreads samples that share a stamp evenly over the interval since the
/// previous distinct stamp (batched delivery). Stamps that go backwards are
/// left alone for the validator to reject.
void spread_batches(std::vector<ImuSample>& s) {
  constexpr double kMaxBatchSpan_s = 0.5;
  constexpr double kFallbackSpacing_s = 0.01;
  std::size_t i = 0;
  double prev_stamp = std::nan("");
  while (i < s.size()) {
    std::size_t j = i + 1;
    while (j < s.size() && s[j].t_s == s[i].t_s) ++j;
    const double stamp = s[i].t_s;
    const std::size_t n = j - i;
    double span = n * kFallbackSpacing_s;
    if (std::isfinite(prev_stamp) && stamp > prev_stamp && stamp - prev_stamp <= kMaxBatchSpan_s) {
      span = stamp - prev_stamp;
    } else if (!std::isfinite(prev_stamp) && j < s.size()) {
      std::size_t k = j + 1;
      while (k < s.size() && s[k].t_s == s[j].t_s) ++k;
      const double next = s[j].t_s - stamp;
      if (next > 0.0 && next <= kMaxBatchSpan_s) span = next / static_cast<double>(k - j) * n;
    }
    if (n > 1 && (!std::isfinite(prev_stamp) || stamp > prev_stamp)) {
      for (std::size_t k = 0; k < n; ++k)
        s[i + k].t_s = stamp - span * static_cast<double>(n - 1 - k) / static_cast<double>(n);
    }
    if (!std::isfinite(prev_stamp) || stamp > prev_stamp) prev_stamp = stamp;
    i = j;
  }
}

}  // namespace

bool parse_format(const std::string& name, ImuFormat& format) {
  if (name == "navigine") format = ImuFormat::kNavigine;
  else if (name == "oxford") format = ImuFormat::kOxford;
  else if (name == "longmont-imu") format = ImuFormat::kLongmontImu;
  else if (name == "generic") format = ImuFormat::kGeneric;
  else return false;
  return true;
}

bool has_absolute_time(ImuFormat format) { return format == ImuFormat::kLongmontImu; }

double default_time_offset_s(ImuFormat format) { return format == ImuFormat::kLongmontImu ? -18.0 : 0.0; }

double unix_to_gps_tow_s(double unix_s) { return gnss::gps_time_from_unix(unix_s).tow_s; }

namespace {

std::size_t numbers_needed(ImuFormat format) {
  if (format == ImuFormat::kOxford) return 6;
  if (format == ImuFormat::kLongmontImu) return 7;
  return 4;
}

/// The sample of one line's numbers (in the format's units), or why not.
std::string sample_from_numbers(const std::vector<double>& v, ImuFormat format, const ImuTimeOptions& time,
                                ImuSample& s, int& gps_week) {
  s.accel_mps2 = Eigen::Vector3d(v[1], v[2], v[3]);
  switch (format) {
    case ImuFormat::kNavigine: s.t_s = v[0] * 1e-3 + time.offset_s; break;
    case ImuFormat::kOxford: s.t_s = v[0] * 1e-9 + time.offset_s; break;
    case ImuFormat::kLongmontImu: {
      if (!gnss::is_valid_unix_time(v[0])) {
        std::ostringstream m;
        m.precision(17);
        m << "time " << v[0] << " s is not a Unix time from 1980-01-06 on";
        return m.str();
      }
      const gnss::GpsTime t = gnss::add_seconds(gnss::gps_time_from_unix(v[0]), time.offset_s);
      s.t_s = t.tow_s;
      gps_week = t.week;
      s.accel_mps2 *= kStandardGravity_mps2;
      s.has_gyro = true;
      s.gyro_radps = Eigen::Vector3d(v[4], v[5], v[6]);
      break;
    }
    case ImuFormat::kGeneric:
      s.t_s = v[0] + time.offset_s;
      if (v.size() == 7) {
        s.has_gyro = true;
        s.gyro_radps = Eigen::Vector3d(v[4], v[5], v[6]);
      }
      break;
  }
  return "";
}

}  // namespace

ImuLog read_imu_log(std::istream& in, ImuFormat format, const ImuTimeOptions& time) {
  ImuLog log;
  std::string line;
  std::vector<double> v;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (is_blank(line) || line[0] == '#') continue;
    if (format == ImuFormat::kGeneric && line.rfind("t_s", 0) == 0) continue;
    if (const std::string bad = parse_numbers(line, v); !bad.empty()) {
      log.issues.push_back({n, bad});
      continue;
    }
    if (format == ImuFormat::kNavigine && n == 1) {
      if (v.size() >= 2) {
        log.has_true_steps = log.has_true_mean_step_length = true;
        log.true_steps = v[0];
        log.true_mean_step_length_m = v[1];
      } else {
        log.issues.push_back({n, "header needs 'true_steps mean_step_length_m'"});
      }
      continue;
    }
    const std::size_t need = numbers_needed(format);
    if (v.size() < need || (format == ImuFormat::kGeneric && v.size() != 4 && v.size() != 7)) {
      log.issues.push_back({n, "expected " + std::to_string(need) + (format == ImuFormat::kGeneric ? " or 7" : "") +
                                   " numbers, got " + std::to_string(v.size())});
      continue;
    }
    ImuSample s;
    int week = 0;
    if (const std::string bad = sample_from_numbers(v, format, time, s, week); !bad.empty()) {
      log.issues.push_back({n, bad});
      continue;
    }
    if (format == ImuFormat::kOxford) {
      log.has_true_steps = true;
      log.true_steps = v[5];
    }
    log.samples.push_back(s);
    log.lines.push_back(n);
    if (has_absolute_time(format)) log.gps_weeks.push_back(week);
  }
  if (format == ImuFormat::kNavigine) spread_batches(log.samples);
  return log;
}

bool read_imu_file(const std::string& path, ImuFormat format, ImuLog& log, std::string& error,
                   const ImuTimeOptions& time) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  log = read_imu_log(in, format, time);
  return true;
}

}  // namespace wns::pdr::io

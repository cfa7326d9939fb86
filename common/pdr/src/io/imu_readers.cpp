#include "wns/pdr/io/imu_readers.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace wns::pdr::io {
namespace {

bool is_separator(char c) { return c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r'; }

/// Splits a line into numbers; false if a field is not a number.
bool parse_numbers(const std::string& line, std::vector<double>& out, std::string& bad_field) {
  out.clear();
  const char* p = line.c_str();
  while (*p) {
    while (*p && is_separator(*p)) ++p;
    if (!*p) break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || (*end && !is_separator(*end)) || errno == ERANGE) {
      const char* q = p;
      while (*q && !is_separator(*q)) ++q;
      bad_field.assign(p, q);
      return false;
    }
    out.push_back(v);
    p = end;
  }
  return true;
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

double unix_to_gps_tow_s(double unix_s) {
  const double gps_s = unix_s - kUnixToGpsOffset_s + kGpsUtcLeapSeconds_s;
  return gps_s - std::floor(gps_s / kSecondsPerWeek_s) * kSecondsPerWeek_s;
}

ImuLog read_imu_log(std::istream& in, ImuFormat format) {
  ImuLog log;
  std::string line;
  std::vector<double> v;
  std::string bad;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (is_blank(line) || line[0] == '#') continue;
    if (format == ImuFormat::kGeneric && line.rfind("t_s", 0) == 0) continue;
    if (!parse_numbers(line, v, bad)) {
      log.issues.push_back({n, "field '" + bad + "' is not a number"});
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
    std::size_t need = 4;
    if (format == ImuFormat::kOxford) need = 6;
    if (format == ImuFormat::kLongmontImu) need = 7;
    if (v.size() < need || (format == ImuFormat::kGeneric && v.size() != 4 && v.size() != 7)) {
      log.issues.push_back({n, "expected " + std::to_string(need) + (format == ImuFormat::kGeneric ? " or 7" : "") +
                                   " numbers, got " + std::to_string(v.size())});
      continue;
    }
    ImuSample s;
    s.accel_mps2 = Eigen::Vector3d(v[1], v[2], v[3]);
    switch (format) {
      case ImuFormat::kNavigine: s.t_s = v[0] * 1e-3; break;
      case ImuFormat::kOxford:
        s.t_s = v[0] * 1e-9;
        log.has_true_steps = true;
        log.true_steps = v[5];
        break;
      case ImuFormat::kLongmontImu:
        s.t_s = unix_to_gps_tow_s(v[0]);
        s.accel_mps2 *= kStandardGravity_mps2;
        s.has_gyro = true;
        s.gyro_radps = Eigen::Vector3d(v[4], v[5], v[6]);
        break;
      case ImuFormat::kGeneric:
        s.t_s = v[0];
        if (v.size() == 7) {
          s.has_gyro = true;
          s.gyro_radps = Eigen::Vector3d(v[4], v[5], v[6]);
        }
        break;
    }
    log.samples.push_back(s);
    log.lines.push_back(n);
  }
  if (format == ImuFormat::kNavigine) spread_batches(log.samples);
  return log;
}

bool read_imu_file(const std::string& path, ImuFormat format, ImuLog& log, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  log = read_imu_log(in, format);
  return true;
}

}  // namespace wns::pdr::io

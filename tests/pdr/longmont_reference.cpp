#include "longmont_reference.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace wns::pdr::test {
namespace {

constexpr double kA_m = 6378137.0;
constexpr double kE2 = 6.69437999014e-3;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// Reference course (direction of motion over +-1 s), false when slower than 0.3 m/s.
bool course_at(const std::vector<ReferenceEpoch>& ref, double t_s, double& course_rad) {
  double n0, e0, n1, e1;
  if (!position_at(ref, t_s - 1.0, n0, e0) || !position_at(ref, t_s + 1.0, n1, e1)) return false;
  if (std::hypot(n1 - n0, e1 - e0) < 0.6) return false;
  course_rad = std::atan2(e1 - e0, n1 - n0);
  return true;
}

}  // namespace

std::vector<ReferenceEpoch> read_pos(const std::string& path) {
  std::vector<ReferenceEpoch> out;
  std::ifstream in(path);
  std::string line;
  double lat0 = 0.0, lon0 = 0.0, rm = 0.0, rn = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '%') continue;
    int y, mo, d, hh, mm;
    double ss, lat, lon, h, q;
    if (std::sscanf(line.c_str(), "%d/%d/%d %d:%d:%lf %lf %lf %lf %lf", &y, &mo, &d, &hh, &mm, &ss, &lat, &lon, &h,
                    &q) != 10)
      continue;
    // Day of week from the civil date (Sakamoto), 0 = Sunday.
    static const int tbl[] = {0, 3, 2, 5, 0, 3, 5, 1, 4, 6, 2, 4};
    const int yy = mo < 3 ? y - 1 : y;
    const int dow = (yy + yy / 4 - yy / 100 + yy / 400 + tbl[mo - 1] + d) % 7;
    if (out.empty()) {
      lat0 = lat;
      lon0 = lon;
      const double s = std::sin(lat0 * kDegToRad);
      const double w = std::sqrt(1.0 - kE2 * s * s);
      rm = kA_m * (1.0 - kE2) / (w * w * w);
      rn = kA_m / w;
    }
    ReferenceEpoch e;
    e.t_s = dow * 86400.0 + hh * 3600.0 + mm * 60.0 + ss;
    e.n_m = (lat - lat0) * kDegToRad * rm;
    e.e_m = (lon - lon0) * kDegToRad * rn * std::cos(lat0 * kDegToRad);
    e.q = static_cast<int>(q);
    out.push_back(e);
  }
  return out;
}

double path_length_m(const std::vector<ReferenceEpoch>& ref, double t0_s, double t1_s, double min_step_m) {
  double total = 0.0;
  bool has_last = false;
  double ln = 0.0, le = 0.0;
  for (const ReferenceEpoch& e : ref) {
    if (e.t_s < t0_s || e.t_s > t1_s) continue;
    if (!has_last) {
      ln = e.n_m;
      le = e.e_m;
      has_last = true;
      continue;
    }
    const double d = std::hypot(e.n_m - ln, e.e_m - le);
    if (d >= min_step_m) {
      total += d;
      ln = e.n_m;
      le = e.e_m;
    }
  }
  return total;
}

bool position_at(const std::vector<ReferenceEpoch>& ref, double t_s, double& n_m, double& e_m) {
  for (std::size_t i = 1; i < ref.size(); ++i) {
    if (ref[i].t_s >= t_s && ref[i - 1].t_s <= t_s) {
      const double dt = ref[i].t_s - ref[i - 1].t_s;
      const double u = dt > 0.0 ? (t_s - ref[i - 1].t_s) / dt : 0.0;
      n_m = ref[i - 1].n_m + u * (ref[i].n_m - ref[i - 1].n_m);
      e_m = ref[i - 1].e_m + u * (ref[i].e_m - ref[i - 1].e_m);
      return true;
    }
  }
  return false;
}

Alignment align(const std::vector<ReferenceEpoch>& ref, const std::vector<StepRecord>& steps, double max_lag_s) {
  Alignment best;
  for (double lag = -max_lag_s; lag <= max_lag_s; lag += 0.25) {
    std::complex<double> sum(0.0, 0.0);
    int n = 0;
    for (const StepRecord& s : steps) {
      double course;
      if (!course_at(ref, s.event.t_s - lag, course)) continue;
      sum += std::polar(1.0, course - s.heading_rad);
      ++n;
    }
    if (n < 20) continue;
    const double c = std::abs(sum) / n;
    if (c > best.concentration) {
      best.concentration = c;
      best.time_offset_s = lag;
      best.heading_offset_rad = std::arg(sum);
    }
  }
  return best;
}

}  // namespace wns::pdr::test

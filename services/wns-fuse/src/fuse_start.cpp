#include "fuse_start.hpp"

#include <cmath>
#include <complex>

namespace wns::fuse {

StartEstimate estimate_start(const std::vector<SppFix>& fixes, const std::vector<wns::nav::StepEvent>& steps,
                             double start_window_s, double course_window_s) {
  StartEstimate s;
  if (fixes.empty()) {
    s.error = "no single point fix to start from";
    return s;
  }
  if (steps.empty()) {
    s.error = "no steps detected in the IMU log";
    return s;
  }
  s.t0 = fixes.front().time;
  const double t0 = s.t0.tow_s;
  const double t_step1 = steps.front().t_s;
  const double start_end = std::min(t0 + start_window_s, std::max(t0, t_step1 - 0.5));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const SppFix& f : fixes) {
    if (f.time.tow_s > start_end) break;
    sum += f.r_ecef_m;
    ++s.fixes_averaged;
  }
  if (s.fixes_averaged == 0) {
    sum = fixes.front().r_ecef_m;
    s.fixes_averaged = 1;
  }
  s.p0 = wns::nav::geodetic_from_ecef(sum / s.fixes_averaged);
  s.clock_bias_m = fixes.front().clock_bias_m;
  const SppFix& last = fixes[static_cast<std::size_t>(std::max(s.fixes_averaged, 2) - 1) % fixes.size()];
  const double span_s = wns::gnss::seconds_between(last.time, fixes.front().time);
  if (span_s > 0.0) s.clock_drift_mps = (last.clock_bias_m - fixes.front().clock_bias_m) / span_s;
  const wns::nav::LocalFrame frame(s.p0);

  // Course: fixes in the last second of [t_step1, t_step1 + course_window_s].
  const double c1 = std::max(t_step1, t0) + course_window_s;
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  int n = 0;
  for (const SppFix& f : fixes) {
    if (f.time.tow_s < c1 - 1.0 || f.time.tow_s > c1) continue;
    d += frame.moved_from_geodetic(wns::nav::geodetic_from_ecef(f.r_ecef_m));
    ++n;
  }
  if (n == 0) {
    s.error = "no single point fix " + std::to_string(course_window_s) + " s after the first step for the course";
    return s;
  }
  d /= n;
  s.course_distance_m = d.norm();
  if (s.course_distance_m < 1.5) {
    s.error = "the fixes moved only " + std::to_string(s.course_distance_m) + " m in the course window";
    return s;
  }
  const double course = std::atan2(d.y(), d.x());
  // The displacement follows the headings psi0 + H_k of the steps taken (H_k: heading turned up to step k).
  std::complex<double> turned(0.0, 0.0);
  double h = 0.0;
  for (const wns::nav::StepEvent& st : steps) {
    if (st.t_s > c1) break;
    h += st.heading_increment_rad;
    turned += std::polar(st.length_m, h);
  }
  s.heading_rad = std::remainder(course - std::arg(turned), 2.0 * wns::nav::kPi);
  s.ok = true;
  return s;
}

}  // namespace wns::fuse

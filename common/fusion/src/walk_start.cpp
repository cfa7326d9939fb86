#include "wns/fusion/walk_start.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace wns::fusion {

std::vector<std::string> WalkStartOptions::validate(const std::string& prefix) const {
  std::vector<std::string> out;
  if (!(start_window_s > 0.0 && start_window_s <= 600.0))
    out.push_back(prefix + ".start_window_s must lie in (0, 600] s");
  if (!(course_window_s > 1.0 && course_window_s <= 600.0))
    out.push_back(prefix + ".course_window_s must lie in (1, 600] s (the course is the mean of its last second)");
  if (!(min_course_m > 0.0 && min_course_m <= 1000.0)) out.push_back(prefix + ".min_course_m must lie in (0, 1000] m");
  if (!(max_hold_s >= start_window_s + course_window_s && max_hold_s <= 3600.0))
    out.push_back(prefix + ".max_hold_s must lie in [start_window_s + course_window_s, 3600] s");
  return out;
}

double walk_start_complete_s(double first_fix_t_s, double first_step_t_s, const WalkStartOptions& o) {
  return std::max(first_step_t_s, first_fix_t_s) + o.course_window_s;
}

namespace {

// The start point: the mean of the fixes up to start_end (at least the first).
void start_point(const std::vector<Fix>& fixes, double start_end, WalkStart& s) {
  nav::Vec3 sum = nav::Vec3::Zero();
  for (const Fix& f : fixes) {
    if (f.t_s > start_end) break;
    sum += f.r_ecef_m;
    ++s.fixes_averaged;
  }
  if (s.fixes_averaged == 0) {
    sum = fixes.front().r_ecef_m;
    s.fixes_averaged = 1;
  }
  s.p0 = nav::geodetic_from_ecef(sum / s.fixes_averaged);
  s.clock_bias_m = fixes.front().clock_bias_m;
  const Fix& last = fixes[static_cast<std::size_t>(std::max(s.fixes_averaged, 2) - 1) % fixes.size()];
  const double span_s = last.t_s - fixes.front().t_s;
  if (span_s > 0.0) s.clock_drift_mps = (last.clock_bias_m - fixes.front().clock_bias_m) / span_s;
}

}  // namespace

WalkStart estimate_walk_start(const std::vector<Fix>& fixes, const std::vector<nav::StepEvent>& steps,
                              const WalkStartOptions& o) {
  WalkStart s;
  if (fixes.empty()) {
    s.error = "no single point fix to start from";
    return s;
  }
  if (steps.empty()) {
    s.error = "no steps detected";
    return s;
  }
  s.t0_s = fixes.front().t_s;
  const double t0 = s.t0_s;
  const double t_step1 = steps.front().t_s;
  start_point(fixes, std::min(t0 + o.start_window_s, std::max(t0, t_step1 - 0.5)), s);
  const nav::LocalFrame frame(s.p0);

  // Course: fixes in the last second of [t_step1, t_step1 + course_window_s].
  const double c1 = walk_start_complete_s(t0, t_step1, o);
  nav::Vec2 d = nav::Vec2::Zero();
  int n = 0;
  for (const Fix& f : fixes) {
    if (f.t_s < c1 - 1.0 || f.t_s > c1) continue;
    d += frame.moved_from_geodetic(nav::geodetic_from_ecef(f.r_ecef_m));
    ++n;
  }
  if (n == 0) {
    s.error = "no single point fix " + std::to_string(o.course_window_s) + " s after the first step for the course";
    return s;
  }
  d /= n;
  s.course_distance_m = d.norm();
  if (s.course_distance_m < o.min_course_m) {
    s.error = "the fixes moved only " + std::to_string(s.course_distance_m) + " m in the course window";
    return s;
  }
  const double course = std::atan2(d.y(), d.x());
  // The displacement follows the headings psi0 + H_k of the steps taken (H_k: heading turned up to step k).
  std::complex<double> turned(0.0, 0.0);
  double h = 0.0;
  for (const nav::StepEvent& st : steps) {
    if (st.t_s > c1) break;
    h += st.heading_increment_rad;
    turned += std::polar(st.length_m, h);
  }
  s.heading_rad = std::remainder(course - std::arg(turned), 2.0 * nav::kPi);
  s.ok = true;
  return s;
}

}  // namespace wns::fusion

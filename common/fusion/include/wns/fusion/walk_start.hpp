// Where and which way a walk starts, from the data alone (no configured
// start point, no scenario): the start point is the mean of the single
// point fixes before the first step, the initial heading the course from
// there to the fixes a few seconds into the walk, less the heading the gyro
// has turned through over those steps. The one estimate both wns-fuse and
// wns-fusion's wearers start from (Engine, StartMethod::kWalk).
#pragma once

#include "wns/nav/geodesy.hpp"
#include "wns/nav/types.hpp"

#include <string>
#include <vector>

namespace wns::fusion {

struct WalkStartOptions {
  double start_window_s = 10.0;  ///< fixes averaged for the start point, before the first step, s
  double course_window_s = 6.0;  ///< the course is taken to the fixes this long after the first step, s
  double min_course_m = 1.5;     ///< the fixes must have moved this far for a course, m
  /// A wearer holds its inputs at most this long (data time) waiting for a
  /// start; older ones are dropped (a walk that never starts holds no more).
  double max_hold_s = 120.0;
  /// One message per bad field, naming it (prefix.start_window_s, ...).
  std::vector<std::string> validate(const std::string& prefix) const;
};

/// A single point fix: ECEF position and receiver clock at a GPS time of week.
struct Fix {
  double t_s = 0.0;
  nav::Vec3 r_ecef_m = nav::Vec3::Zero();
  double clock_bias_m = 0.0;
};

struct WalkStart {
  bool ok = false;
  std::string error;  ///< why not, when !ok
  double t0_s = 0.0;  ///< time of the first fix: the filter starts here
  nav::Geodetic p0;
  double heading_rad = 0.0;
  double clock_bias_m = 0.0;
  double clock_drift_mps = 0.0;  ///< from the clock of the fixes over the start window
  int fixes_averaged = 0;
  double course_distance_m = 0.0;  ///< distance the course was taken over
};

/// fixes and steps in time order, times of week in the same week.
WalkStart estimate_walk_start(const std::vector<Fix>& fixes, const std::vector<nav::StepEvent>& steps,
                              const WalkStartOptions& options);

/// The data time after which estimate_walk_start has every fix and step it
/// uses, given the first fix and the first step: the course window's end.
double walk_start_complete_s(double first_fix_t_s, double first_step_t_s, const WalkStartOptions& options);

}  // namespace wns::fusion

// Where and which way the walk starts: the start point is the mean of the
// single point fixes before the first step, the initial heading the course
// from there to the fixes a few seconds into the walk, less the heading the
// gyro has turned through over those steps.
#pragma once

#include <wns/gnss/gnss_time.hpp>
#include <wns/nav/geodesy.hpp>
#include <wns/nav/types.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wns::fuse {

struct SppFix {
  wns::gnss::GpsTime time;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  double clock_bias_m = 0.0;
};

struct StartEstimate {
  bool ok = false;
  std::string error;
  wns::gnss::GpsTime t0;          ///< time of the first fix: the filter starts here
  wns::nav::Geodetic p0;
  double heading_rad = 0.0;
  double clock_bias_m = 0.0;
  double clock_drift_mps = 0.0;    ///< from the clock of the fixes over the start window
  int fixes_averaged = 0;
  double course_distance_m = 0.0;  ///< distance the course was taken over
};

/// fixes in time order; steps with t_s in the fixes' time of week (same week).
StartEstimate estimate_start(const std::vector<SppFix>& fixes, const std::vector<wns::nav::StepEvent>& steps,
                             double start_window_s, double course_window_s);

}  // namespace wns::fuse

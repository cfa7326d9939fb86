// The Longmont walk's RTK reference (RTKLIB .pos) and helpers to compare a
// dead-reckoned step track with it. Test support only.
#pragma once

#include "wns/pdr/front_end.hpp"

#include <string>
#include <vector>

namespace wns::pdr::test {

struct ReferenceEpoch {
  double t_s = 0.0;  ///< GPS time of week
  double n_m = 0.0;  ///< north of the first epoch
  double e_m = 0.0;  ///< east of the first epoch
  int q = 0;         ///< RTKLIB quality: 1 fixed, 2 float
};

/// Reads the epochs of a .pos file (GPST time, lat, lon in degrees).
std::vector<ReferenceEpoch> read_pos(const std::string& path);

/// Horizontal path length between t0 and t1, counting a point only once it
/// is min_step_m from the last counted one (removes jitter while standing).
double path_length_m(const std::vector<ReferenceEpoch>& ref, double t0_s, double t1_s, double min_step_m = 0.2);

/// Linear interpolation of the reference position at t; false outside.
bool position_at(const std::vector<ReferenceEpoch>& ref, double t_s, double& n_m, double& e_m);

struct Alignment {
  double time_offset_s = 0.0;       ///< imu clock minus reference clock
  double heading_offset_rad = 0.0;  ///< reference course minus integrated heading
  double concentration = 0.0;       ///< |mean of exp(i (course - heading))|, 1 = perfect
};

/// Finds the clock offset in [-max_lag_s, max_lag_s] and the heading offset
/// that best match the integrated heading at the steps to the reference's course.
Alignment align(const std::vector<ReferenceEpoch>& ref, const std::vector<StepRecord>& steps, double max_lag_s);

}  // namespace wns::pdr::test

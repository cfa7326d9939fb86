// Raw inertial input of the WNS front end.
//
// Units: accelerometer specific force in m/s^2, gyro rate in rad/s, both in
// the sensor's own frame (any orientation: the front end finds gravity).
// t_s is the sample time in seconds (GPS time of week in the navigation
// core; any monotonic clock works for the front end itself).
#pragma once

#include <Eigen/Core>

namespace wns::pdr {

constexpr double kStandardGravity_mps2 = 9.80665;

struct ImuSample {
  double t_s = 0.0;
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  bool has_gyro = false;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
};

}  // namespace wns::pdr

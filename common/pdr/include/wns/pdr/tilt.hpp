// Gravity direction from the low-passed accelerometer, and the two signals
// the front end derives from it:
//   - vertical acceleration a_up = a . u - |g_lp|  (u = g_lp / |g_lp|, the
//     direction the specific force points at rest, i.e. up), m/s^2;
//   - yaw rate about the down axis w_down = -w . u (rad/s), positive for a
//     turn from north toward east, as heading psi is defined in the n frame.
// Both are independent of how the device is worn or held, as long as the
// device's orientation changes slowly compared with the filter time constant.
#pragma once

#include "wns/pdr/low_pass.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace wns::pdr {

struct TiltOptions {
  double gravity_cutoff_hz = 0.25;  ///< low-pass cutoff of the gravity estimate
};

class TiltCompensator {
 public:
  explicit TiltCompensator(const TiltOptions& options = {}) : gravity_(options.gravity_cutoff_hz) {}

  /// Feeds one accelerometer sample; returns the vertical acceleration.
  double update(const Eigen::Vector3d& accel_mps2, double dt_s);

  /// Unit vector of "up" in the sensor frame (valid after the first update).
  const Eigen::Vector3d& up() const { return up_; }
  double gravity_mps2() const { return gravity_norm_mps2_; }
  double yaw_rate_down_radps(const Eigen::Vector3d& gyro_radps) const { return -gyro_radps.dot(up_); }
  void reset() { gravity_.reset(); }

 private:
  FirstOrderLowPass<Eigen::Vector3d> gravity_;
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitZ();
  double gravity_norm_mps2_ = 9.80665;
};

/// Integrates the yaw rate (trapezoid rule) at the gyro rate. An interval
/// longer than max_dt_s is a gap: it is not integrated (the heading change
/// over it is unknown) and it is counted.
class HeadingIntegrator {
 public:
  explicit HeadingIntegrator(double max_dt_s = 0.5) : max_dt_s_(max_dt_s) {}
  void update(double t_s, double yaw_rate_radps);
  double heading_rad() const { return heading_rad_; }
  std::size_t gaps() const { return gaps_; }

 private:
  double max_dt_s_;
  bool has_last_ = false;
  double last_t_s_ = 0.0;
  double last_rate_radps_ = 0.0;
  double heading_rad_ = 0.0;
  std::size_t gaps_ = 0;
};

}  // namespace wns::pdr

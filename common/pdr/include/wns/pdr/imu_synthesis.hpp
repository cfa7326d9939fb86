// Raw IMU samples of a waist-worn sensor for a walk given step by step, so
// the whole chain can run from raw samples in simulation.
//
// Step k covers (t_{k-1}, t_k], phase phi in (0, 1]. In the body frame
// (x forward, y right, z down, level: roll = pitch = 0):
//   vertical (up)  a_up  = A_k [cos(2 pi phi) + h2 cos(4 pi phi) + h3 cos(6 pi phi)]
//                  peaks at the step instants; A_k from the inverse Weinberg
//                  relation pp = (l_k / k_w)^4, A_k = pp / (2 (1 + h2 + h3));
//                  the first step of the walk fades in (sin^2 window);
//   forward sway   a_fwd = forward_ratio * A_k sin(2 pi phi)
//   lateral sway   a_lat = lateral_ratio * A_k (-1)^k sin(pi phi)   (half the step frequency)
//   specific force f_b = (a_fwd, a_lat, -a_up - g) + noise, then rotated by sensor_from_body;
//   heading        psi linear in time from psi_{k-1} to psi_k over each step;
//   gyro           (0, 0, dpsi/dt + bias) + noise, rotated by sensor_from_body.
// Before the first step and after the last the walker stands still.
#pragma once

#include "wns/pdr/imu_sample.hpp"

#include <Eigen/Core>

#include <vector>

namespace wns::pdr {

/// One step of the walk to synthesize.
struct SynthesisStep {
  double t_s = 0.0;           ///< end of the step (heel strike)
  double frequency_hz = 2.0;  ///< 1 / duration of the step
  double length_m = 0.7;
  double heading_rad = 0.0;  ///< heading reached at t_s (from north toward east)
};

struct SynthesisOptions {
  double rate_hz = 100.0;
  double standing_before_s = 2.0;
  double standing_after_s = 2.0;
  double weinberg_k = 0.48;
  double harmonic2 = 0.25;
  double harmonic3 = 0.10;
  double forward_ratio = 0.5;
  double lateral_ratio = 0.3;
  double accel_noise_mps2 = 0.05;   ///< white noise, 1 sigma per axis per sample
  double gyro_noise_radps = 0.002;  ///< white noise, 1 sigma per axis per sample
  double gyro_bias_z_radps = 0.0;   ///< constant bias on the body down axis
  Eigen::Matrix3d sensor_from_body = Eigen::Matrix3d::Identity();
  unsigned seed = 1;
};

std::vector<ImuSample> synthesize_imu(const std::vector<SynthesisStep>& steps, const SynthesisOptions& options);

}  // namespace wns::pdr

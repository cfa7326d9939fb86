// The whole chain from raw samples in simulation: a run's true walk is
// turned into waist IMU samples (wns::pdr::synthesize_imu with the
// scenario's gyro bias and noise), the WNS front end detects the steps and
// their lengths and heading increments, and the run's data is rebuilt on
// those detected steps (truth and receiver clock interpolated at their times).
#pragma once

#include "wns/sim/generator.hpp"

namespace wns::sim {

struct RawImuOptions {
  double weinberg_k = 0.48;  ///< step-length model of the front end (calibrate_weinberg_k)
  double accel_noise_mps2 = 0.05;
};

/// The run with its steps replaced by the front end's. Steps detected before
/// the first true step or after the last are dropped.
RunData with_front_end_steps(const Scenario& s, const RunData& run, int run_index, const RawImuOptions& options);

/// The Weinberg constant that makes the front end's step lengths match the
/// truth on a calibration walk (run `calibration_run`, not one of the scored runs).
double calibrate_weinberg_k(const Scenario& s, const nav::LocalFrame& frame, int calibration_run, std::uint64_t seed);

}  // namespace wns::sim

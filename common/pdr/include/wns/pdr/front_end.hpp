// The WNS front end (the paper's Fig. 2, sensor side): raw IMU samples in,
// step events (time, frequency, length, heading increment) out.
//
//   sample -> validator -> tilt compensation (gravity from low-passed accel)
//          -> vertical accel -> low-pass -> step detector -> features
//          -> step-length model;  gyro -> yaw rate about the vertical
//          -> heading integrated at the gyro rate -> increment per step.
// Accelerometer-only input works: the heading increments are then zero.
#pragma once

#include "wns/nav/types.hpp"
#include "wns/pdr/imu_sample.hpp"
#include "wns/pdr/low_pass.hpp"
#include "wns/pdr/sample_validator.hpp"
#include "wns/pdr/step_detector.hpp"
#include "wns/pdr/step_length.hpp"
#include "wns/pdr/tilt.hpp"

#include <cstdint>
#include <vector>

namespace wns::pdr {

/// The stated error model behind each step's published sigmas (StepEvent
/// length_sigma_m, length_bias_sigma_m, heading_increment_sigma_rad). A term left
/// at 0 is not stated, and its sigma is published as 0 (the filter then uses its own):
///   heading_increment_sigma = gyro_noise_density * sqrt(T)        (angle random walk over the step's T)
///   length_sigma            = l sqrt(white_fraction^2 + (1 - quality)^2)
///   length_bias_sigma       = l * bias_fraction
/// The (1 - quality) term reads the detector's confidence as the chance that the
/// interval does not hold exactly one step: a step missed or split errs by about l.
/// A step filled by the detector's weaker path (inferred from the cadence, no peak
/// of its own, DetectedStep::filled) has quality = DetectorOptions::filled_quality
/// (0.5), so its length sigma is about l / 2 against l * white_fraction for a
/// regular detected step; its heading increment splits the gyro's integral over
/// the interval in proportion to time (the sum over the interval stays exact) and
/// keeps the same gyro-noise sigma.
/// The fractions come from the step-length model's residuals on a walk with a known
/// length (white: half the mean square of step-to-step differences; bias: the rest).
struct StepUncertaintyModel {
  double gyro_noise_density_radps_rthz = 0.0;
  double length_white_fraction = 0.0;
  double length_bias_fraction = 0.0;
};

struct FrontEndOptions {
  StepUncertaintyModel uncertainty;
  ValidatorOptions validator;
  TiltOptions tilt;
  double step_signal_cutoff_hz = 3.0;  ///< low-pass of the vertical acceleration
  DetectorOptions detector;
};

/// A released step with what produced it (for training and reports).
struct StepRecord {
  nav::StepEvent event;
  StepFeatures features;
  double heading_rad = 0.0;  ///< integrated heading at the step (bias not removed)
  bool filled = false;       ///< released by the detector's weaker path (DetectedStep::filled)
};

class FrontEnd {
 public:
  /// length_model must outlive the front end.
  FrontEnd(const FrontEndOptions& options, const StepLengthModel& length_model);

  /// Processes one sample; returns its verdict. Released steps go to steps().
  SampleVerdict process(const ImuSample& sample);
  /// End of input: closes the current bout.
  void finish() { detector_.finish(); }

  const std::vector<StepRecord>& steps() const { return steps_; }
  std::vector<StepRecord> take_steps();
  const ValidationCounters& validation() const { return validator_.counters(); }
  const DetectorCounters& detection() const { return detector_.counters(); }
  double heading_rad() const { return heading_.heading_rad(); }

 private:
  void emit(const DetectedStep& d);

  FrontEndOptions options_;
  const StepLengthModel& length_model_;
  SampleValidator validator_;
  TiltCompensator tilt_;
  SecondOrderLowPass<double> step_signal_;
  HeadingIntegrator heading_;
  StepDetector detector_;
  std::vector<DetectedStep> detected_;
  std::vector<StepRecord> steps_;
  bool has_last_ = false;
  double last_t_s_ = 0.0;
  bool has_emitted_ = false;
  double last_step_t_s_ = 0.0;
  double last_step_heading_rad_ = 0.0;
  std::uint64_t step_index_ = 0;
};

}  // namespace wns::pdr

#include "wns/pdr/front_end.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wns::pdr {

FrontEnd::FrontEnd(const FrontEndOptions& options, const StepLengthModel& length_model)
    : options_(options),
      length_model_(length_model),
      validator_(options.validator),
      tilt_(options.tilt),
      step_signal_(options.step_signal_cutoff_hz),
      heading_(options.validator.max_gap_s),
      detector_(options.detector) {
  detected_.reserve(16);
}

SampleVerdict FrontEnd::process(const ImuSample& s) {
  const SampleVerdict verdict = validator_.check(s);
  if (!is_accepted(verdict)) return verdict;
  double dt = has_last_ ? s.t_s - last_t_s_ : 0.0;
  if (verdict == SampleVerdict::kAcceptedAfterGap) {
    // Restart the filters rather than bridge the gap.
    tilt_.reset();
    step_signal_.reset();
    dt = 0.0;
  }
  has_last_ = true;
  last_t_s_ = s.t_s;

  const double a_up = tilt_.update(s.accel_mps2, dt);
  if (s.has_gyro) heading_.update(s.t_s, tilt_.yaw_rate_down_radps(s.gyro_radps));
  const double a_filtered = step_signal_.update(a_up, dt);

  detector_.update(s.t_s, a_filtered, heading_.heading_rad(), detected_);
  if (!detected_.empty()) {
    for (const DetectedStep& d : detected_) emit(d);
    detected_.clear();
  }
  return verdict;
}

void FrontEnd::emit(const DetectedStep& d) {
  StepRecord r;
  r.features = d.features;
  r.heading_rad = d.heading_rad;
  r.filled = d.filled;
  nav::StepEvent& e = r.event;
  e.t_s = d.t_s;
  e.index = ++step_index_;
  e.frequency_hz = d.features.frequency_hz;
  e.length_m = length_model_.length_m(d.features);
  // The increment covers everything since the previous released step, so
  // the sum of increments is the integrated heading (standing turns included).
  e.heading_increment_rad = d.heading_rad - last_step_heading_rad_;
  e.duration_s = has_emitted_ ? d.t_s - last_step_t_s_ : d.interval_s;
  e.quality = d.quality;
  // The stated uncertainty model (StepUncertaintyModel).
  const StepUncertaintyModel& u = options_.uncertainty;
  e.heading_increment_sigma_rad = u.gyro_noise_density_radps_rthz * std::sqrt(e.duration_s);
  if (u.length_white_fraction > 0.0) {
    e.length_sigma_m = e.length_m * std::hypot(u.length_white_fraction, 1.0 - std::clamp(e.quality, 0.0, 1.0));
  }
  e.length_bias_sigma_m = e.length_m * u.length_bias_fraction;
  has_emitted_ = true;
  last_step_t_s_ = d.t_s;
  last_step_heading_rad_ = d.heading_rad;
  steps_.push_back(r);
}

std::vector<StepRecord> FrontEnd::take_steps() {
  std::vector<StepRecord> out;
  out.swap(steps_);
  return out;
}

}  // namespace wns::pdr

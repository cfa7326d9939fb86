#include "wns/pdr/step_detector.hpp"

#include <algorithm>
#include <cmath>

namespace wns::pdr {

std::string validate(const DetectorOptions& o) {
  if (!(o.min_step_interval_s > 0.0)) return "min_step_interval_s must be > 0";
  if (!(o.max_step_interval_s > o.min_step_interval_s)) return "max_step_interval_s must be > min_step_interval_s";
  if (!(o.start_floor_mps2 > 0.0)) return "start_floor_mps2 must be > 0";
  if (!(o.noise_floor_mps2 > 0.0 && o.noise_floor_mps2 <= o.start_floor_mps2))
    return "noise_floor_mps2 must be in (0, start_floor_mps2]";
  if (!(o.walk_floor_ratio >= 0.0)) return "walk_floor_ratio must be >= 0";
  if (!(o.amplitude_tau_s > 0.0)) return "amplitude_tau_s must be > 0";
  if (!(o.peak_ratio >= 0.0 && o.valley_ratio >= 0.0)) return "peak_ratio and valley_ratio must be >= 0";
  if (!(o.peak_average_weight > 0.0 && o.peak_average_weight <= 1.0)) return "peak_average_weight must be in (0, 1]";
  if (!(o.cadence_weight > 0.0 && o.cadence_weight <= 1.0)) return "cadence_weight must be in (0, 1]";
  if (o.steps_to_confirm < 2) return "steps_to_confirm must be >= 2";
  if (!(o.max_interval_ratio > 1.0)) return "max_interval_ratio must be > 1";
  if (!(o.fill_tolerance >= 0.0 && o.fill_tolerance < 0.5)) return "fill_tolerance must be in [0, 0.5)";
  if (!(o.fill_energy_ratio >= 0.0)) return "fill_energy_ratio must be >= 0";
  if (!(o.filled_quality >= 0.0 && o.filled_quality <= 1.0)) return "filled_quality must be in [0, 1]";
  return {};
}

StepDetector::StepDetector(const DetectorOptions& options) : options_(options) {
  held_.reserve(options_.steps_to_confirm + 1);
}

double StepDetector::amplitude_rms_mps2() const { return std::sqrt(mean_square_m2ps4_); }

double StepDetector::upper_threshold_mps2() const {
  // Outside a confirmed bout the start floor; inside, the walk's own energy
  // down to the noise floor (step_detector.hpp).
  double floor = options_.start_floor_mps2;
  if (confirmed_) {
    const double walk = std::max(options_.noise_floor_mps2, options_.walk_floor_ratio * amplitude_rms_mps2());
    floor = std::min(floor, walk);
  }
  return std::max(floor, options_.peak_ratio * peak_mean_mps2_);
}

double StepDetector::bout_silence_s() const {
  if (!confirmed_ || options_.max_filled_steps == 0 || cadence_s_ <= 0.0) return options_.max_step_interval_s;
  const double periods = static_cast<double>(options_.max_filled_steps + 1) + options_.fill_tolerance;
  return std::clamp(periods * cadence_s_, options_.max_step_interval_s, 2.0 * options_.max_step_interval_s);
}

void StepDetector::update(double t_s, double a, double heading_rad, std::vector<DetectedStep>& out) {
  window_.add(a);
  if (t_s > last_update_t_s_ && last_update_t_s_ > 0.0) {
    const double dt = t_s - last_update_t_s_;
    mean_square_m2ps4_ += dt / (options_.amplitude_tau_s + dt) * (a * a - mean_square_m2ps4_);
  }
  const double silence = has_last_ && last_interval_s_ > 0.0 ? options_.silence_ratio * last_interval_s_
                                                             : options_.max_step_interval_s;
  if (peak_mean_mps2_ > 0.0 && t_s - last_candidate_t_s_ > silence && t_s > last_update_t_s_)
    peak_mean_mps2_ *= std::exp(-(t_s - last_update_t_s_) / options_.peak_decay_s);
  last_update_t_s_ = t_s;
  // A silence longer than the longest step (or than the filled gap) ends the bout.
  if (has_last_ && t_s - last_.t_s > bout_silence_s() && state_ == PeakState::kBelow) end_bout();
  const double upper = upper_threshold_mps2();
  if (state_ == PeakState::kBelow) {
    if (a > upper) {
      state_ = PeakState::kAbove;
      current_ = Candidate{t_s, a, heading_rad, {}};
    }
    return;
  }
  if (a > current_.height_mps2) {
    current_.t_s = t_s;
    current_.height_mps2 = a;
    current_.heading_rad = heading_rad;
  }
  if (a < -options_.valley_ratio * upper) {
    state_ = PeakState::kBelow;
    ++counters_.candidates;
    on_candidate(current_, out);
  }
}

void StepDetector::on_candidate(const Candidate& c_in, std::vector<DetectedStep>& out) {
  Candidate c = c_in;
  last_candidate_t_s_ = c.t_s;
  const double w = options_.peak_average_weight;
  peak_mean_mps2_ = peak_mean_mps2_ == 0.0 ? c.height_mps2 : (1.0 - w) * peak_mean_mps2_ + w * c.height_mps2;

  if (has_last_) {
    const double interval = c.t_s - last_.t_s;
    if (interval < options_.min_step_interval_s) {
      // Too close: keep the higher peak. A released step cannot be taken back,
      // so a confirmed bout keeps its last step and drops the newcomer.
      ++counters_.merged;
      if (!confirmed_ && c.height_mps2 > last_.height_mps2 && !held_.empty()) {
        c.features = held_.back().features;
        held_.back() = c;
        last_ = c;
      }
      return;
    }
    if (interval > bout_silence_s()) end_bout();
  }

  c.features = window_.features(has_last_ ? c.t_s - last_.t_s : 0.0);
  window_.reset();

  if (!has_last_) {
    ++counters_.bouts;
    has_last_ = true;
    confirmed_ = false;
    held_.clear();
    held_.push_back(c);
    last_ = c;
    last_interval_s_ = 0.0;
    cadence_s_ = 0.0;
    step_variance_m2ps4_ = 0.0;
    return;
  }
  const double interval = c.t_s - last_.t_s;
  if (confirmed_) {
    on_confirmed(c, interval, out);
  } else {
    on_unconfirmed(c, interval, out);
  }
}

void StepDetector::note_interval(double interval_s, double variance_m2ps4) {
  const double w = options_.cadence_weight;
  cadence_s_ = cadence_s_ == 0.0 ? interval_s : (1.0 - w) * cadence_s_ + w * interval_s;
  step_variance_m2ps4_ = step_variance_m2ps4_ == 0.0 ? variance_m2ps4
                                                     : (1.0 - w) * step_variance_m2ps4_ + w * variance_m2ps4;
}

void StepDetector::on_unconfirmed(const Candidate& c, double interval, std::vector<DetectedStep>& out) {
  const bool regular = last_interval_s_ == 0.0 || (interval < options_.max_interval_ratio * last_interval_s_ &&
                                                   last_interval_s_ < options_.max_interval_ratio * interval);
  if (!regular) {
    // Irregular: restart the bout at the previous candidate.
    counters_.discarded += held_.size() - 1;
    const Candidate prev = held_.back();
    held_.clear();
    held_.push_back(prev);
  }
  held_.push_back(c);
  last_interval_s_ = interval;
  last_ = c;
  if (held_.size() < options_.steps_to_confirm) return;
  confirmed_ = true;
  cadence_s_ = 0.0;
  step_variance_m2ps4_ = 0.0;
  for (std::size_t i = 0; i < held_.size(); ++i) {
    const bool first = i == 0;
    const double iv = first ? held_[1].t_s - held_[0].t_s : held_[i].t_s - held_[i - 1].t_s;
    const double prev_iv = i >= 2 ? held_[i - 1].t_s - held_[i - 2].t_s : iv;
    Candidate h = held_[i];
    if (first) h.features = held_[1].features;
    if (!first) note_interval(iv, h.features.variance_m2ps4);
    release(h, iv, prev_iv, first, out);
  }
  held_.clear();
}

std::size_t StepDetector::missed_steps(const Candidate& c, double interval) const {
  if (options_.max_filled_steps == 0 || cadence_s_ <= 0.0) return 0;
  if (interval <= options_.max_interval_ratio * cadence_s_) return 0;
  const double n = std::round(interval / cadence_s_);
  if (n < 2.0 || n - 1.0 > static_cast<double>(options_.max_filled_steps)) return 0;
  if (std::abs(interval / n - cadence_s_) > options_.fill_tolerance * cadence_s_) return 0;
  // The walk's energy went on over the interval: not a pause.
  if (c.features.variance_m2ps4 < options_.fill_energy_ratio * step_variance_m2ps4_) return 0;
  return static_cast<std::size_t>(n) - 1;
}

void StepDetector::on_confirmed(const Candidate& c_in, double interval, std::vector<DetectedStep>& out) {
  Candidate c = c_in;
  const std::size_t missed = missed_steps(c, interval);
  if (missed > 0) {
    // The weaker path: n - 1 steps at even spacing, heading interpolated,
    // the interval's features shared by its n steps.
    const double n = static_cast<double>(missed + 1);
    const double step = interval / n;
    c.features.frequency_hz = 1.0 / step;
    for (std::size_t k = 1; k <= missed; ++k) {
      const double u = static_cast<double>(k) / n;
      Candidate f = c;
      f.t_s = last_.t_s + u * interval;
      f.heading_rad = last_.heading_rad + u * (c.heading_rad - last_.heading_rad);
      release(f, step, cadence_s_, false, out);
      out.back().filled = true;
      out.back().quality = options_.filled_quality;
      ++counters_.filled;
    }
    interval = step;
  }
  note_interval(interval, c.features.variance_m2ps4);
  release(c, interval, last_interval_s_, false, out);
  last_interval_s_ = interval;
  last_ = c;
}

void StepDetector::release(const Candidate& c, double interval_s, double prev_interval_s, bool first,
                           std::vector<DetectedStep>& out) {
  DetectedStep s;
  s.t_s = c.t_s;
  s.interval_s = interval_s;
  s.heading_rad = c.heading_rad;
  s.features = c.features;
  s.features.frequency_hz = interval_s > 0.0 ? 1.0 / interval_s : 0.0;
  const double ratio = prev_interval_s > 0.0 ? interval_s / prev_interval_s : 1.0;
  s.quality = std::clamp(1.0 - std::abs(std::log(ratio)), 0.0, 1.0);
  s.first_of_bout = first;
  out.push_back(s);
}

void StepDetector::end_bout() {
  if (!confirmed_) counters_.discarded += held_.size();
  held_.clear();
  has_last_ = false;
  confirmed_ = false;
  last_interval_s_ = 0.0;
  cadence_s_ = 0.0;
}

void StepDetector::finish() { end_bout(); }

}  // namespace wns::pdr

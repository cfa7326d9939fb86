#include "wns/pdr/step_detector.hpp"

#include <algorithm>
#include <cmath>

namespace wns::pdr {

StepDetector::StepDetector(const DetectorOptions& options) : options_(options) {
  held_.reserve(options_.steps_to_confirm + 1);
}

double StepDetector::upper_threshold_mps2() const {
  return std::max(options_.min_peak_mps2, options_.peak_ratio * peak_mean_mps2_);
}

void StepDetector::update(double t_s, double a, double heading_rad, std::vector<DetectedStep>& out) {
  window_.add(a);
  const double silence = has_last_ && last_interval_s_ > 0.0 ? options_.silence_ratio * last_interval_s_
                                                              : options_.max_step_interval_s;
  if (peak_mean_mps2_ > 0.0 && t_s - last_candidate_t_s_ > silence && t_s > last_update_t_s_)
    peak_mean_mps2_ *= std::exp(-(t_s - last_update_t_s_) / options_.peak_decay_s);
  last_update_t_s_ = t_s;
  // A silence longer than the longest step ends the bout.
  if (has_last_ && t_s - last_.t_s > options_.max_step_interval_s && state_ == PeakState::kBelow) {
    end_bout();
  }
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
    if (interval > options_.max_step_interval_s) end_bout();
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
    return;
  }

  const double interval = c.t_s - last_.t_s;
  const bool regular = last_interval_s_ == 0.0 ||
                       (interval < options_.max_interval_ratio * last_interval_s_ &&
                        last_interval_s_ < options_.max_interval_ratio * interval);
  if (!confirmed_) {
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
    if (held_.size() >= options_.steps_to_confirm) {
      confirmed_ = true;
      for (std::size_t i = 0; i < held_.size(); ++i) {
        const bool first = i == 0;
        const double iv = first ? held_[1].t_s - held_[0].t_s : held_[i].t_s - held_[i - 1].t_s;
        const double prev_iv = i >= 2 ? held_[i - 1].t_s - held_[i - 2].t_s : iv;
        Candidate h = held_[i];
        if (first) h.features = held_[1].features;
        release(h, iv, prev_iv, first, out);
      }
      held_.clear();
    }
    return;
  }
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
}

void StepDetector::finish() { end_bout(); }

}  // namespace wns::pdr

// Step detector on the low-passed vertical acceleration (gravity removed).
//
// Peak state machine with hysteresis:
//   kBelow --(a > upper)--> kAbove (track the maximum)
//   kAbove --(a < lower)--> kBelow, the maximum becomes a candidate peak.
// upper = max(min_peak_mps2, peak_ratio * running mean of accepted peaks),
// lower = -valley_ratio * upper. When no candidate has come for
// silence_ratio times the last step interval, the peak mean decays with time
// constant peak_decay_s, so a sudden drop in amplitude (slower, shorter
// steps) is followed within a step or two. Two candidates closer than
// min_step_interval_s keep the higher one.
//
// Walking bouts: candidates are held until steps_to_confirm of them follow
// each other with intervals in [min, max]_step_interval_s and consecutive
// intervals within max_interval_ratio of each other; then the bout is
// confirmed and the held steps are released. A longer silence ends the bout;
// unconfirmed candidates are discarded. This rejects standing, shuffling and
// a device being picked up or set down (isolated or irregular peaks).
#pragma once

#include "wns/pdr/step_features.hpp"

#include <cstddef>
#include <vector>

namespace wns::pdr {

struct DetectorOptions {
  double min_step_interval_s = 1.0 / 3.0;  ///< 3 Hz
  double max_step_interval_s = 1.0 / 0.8;  ///< 0.8 Hz
  double min_peak_mps2 = 0.3;              ///< absolute floor of the upper threshold
  double peak_ratio = 0.4;                 ///< upper threshold relative to the typical peak
  double valley_ratio = 0.2;               ///< lower threshold below zero, relative to upper
  double peak_average_weight = 0.2;        ///< weight of a new peak in the running peak mean
  double silence_ratio = 1.5;              ///< silence, in last step intervals, before the peak mean decays
  double peak_decay_s = 0.3;               ///< time constant of that decay
  std::size_t steps_to_confirm = 4;        ///< candidates that start a bout
  double max_interval_ratio = 1.8;         ///< regularity: consecutive intervals within this ratio
};

/// One step as the detector releases it.
struct DetectedStep {
  double t_s = 0.0;          ///< time of the step's peak
  double interval_s = 0.0;   ///< time since the previous step of the bout (next step's for the first)
  double heading_rad = 0.0;  ///< integrated heading at t_s (the caller's value)
  StepFeatures features;
  double quality = 1.0;      ///< regularity of the interval, in [0, 1]
  bool first_of_bout = false;
};

struct DetectorCounters {
  std::size_t candidates = 0;
  std::size_t merged = 0;       ///< candidates absorbed by a higher one within min interval
  std::size_t discarded = 0;    ///< candidates of bouts never confirmed
  std::size_t bouts = 0;
};

class StepDetector {
 public:
  explicit StepDetector(const DetectorOptions& options = {});

  /// Feeds one sample of the low-passed vertical acceleration; confirmed
  /// steps are appended to out. heading_rad is stored with candidates.
  void update(double t_s, double a_up_mps2, double heading_rad, std::vector<DetectedStep>& out);

  /// Ends the current bout (end of data); confirmed steps are already out.
  void finish();

  const DetectorCounters& counters() const { return counters_; }
  double upper_threshold_mps2() const;

 private:
  enum class PeakState { kBelow, kAbove };
  struct Candidate {
    double t_s;
    double height_mps2;
    double heading_rad;
    StepFeatures features;  ///< over the window ending at this candidate
  };

  void on_candidate(const Candidate& c, std::vector<DetectedStep>& out);
  void end_bout();
  void release(const Candidate& c, double interval_s, double prev_interval_s, bool first,
               std::vector<DetectedStep>& out);

  DetectorOptions options_;
  DetectorCounters counters_;
  PeakState state_ = PeakState::kBelow;
  double peak_mean_mps2_ = 0.0;
  double last_candidate_t_s_ = 0.0;
  double last_update_t_s_ = 0.0;
  Candidate current_{};          ///< maximum being tracked in kAbove
  FeatureAccumulator window_;    ///< samples since the last candidate
  bool has_last_ = false;        ///< a candidate exists in the current bout
  Candidate last_{};
  double last_interval_s_ = 0.0;
  bool confirmed_ = false;
  std::vector<Candidate> held_;  ///< candidates of an unconfirmed bout
};

}  // namespace wns::pdr

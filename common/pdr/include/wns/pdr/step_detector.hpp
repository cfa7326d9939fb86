// Step detector on the low-passed vertical acceleration (gravity removed).
//
// Peak state machine with hysteresis:
//   kBelow --(a > upper)--> kAbove (track the maximum)
//   kAbove --(a < lower)--> kBelow, the maximum becomes a candidate peak.
// upper = max(floor, peak_ratio * running mean of accepted peaks),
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
//
// The floor adapts to the signal it gets (a held device's steps are several
// times weaker than a pocketed or worn one's):
//   outside a confirmed bout   floor = start_floor_mps2 (a bout has to start
//                              with steps_to_confirm regular peaks above it);
//   inside a confirmed bout    floor = min(start_floor_mps2,
//                                          max(noise_floor_mps2, walk_floor_ratio * a_rms))
//   with a_rms the running RMS of the signal, a_rms^2 += dt / (amplitude_tau_s + dt) (a^2 - a_rms^2),
//   i.e. once walking is established the detector follows the walk's own
//   energy down to the sensor's noise.
//
// Second, weaker path: inside a confirmed bout, an interval that holds n >= 2
// periods of the bout's cadence T (the running mean of its intervals),
//   interval > max_interval_ratio * T  and  |interval / n - T| <= fill_tolerance * T,  n - 1 <= max_filled_steps,
// over which the signal kept the walk's energy (variance over the interval
// >= fill_energy_ratio * the bout's mean step variance), is taken as n steps
// of which n - 1 were too weak to cross the threshold: they are released at
// even spacing, flagged filled, with quality filled_quality. A bout in which
// steps may be filled ends only after (max_filled_steps + 1) T + fill_tolerance T
// of silence (at most 2 max_step_interval_s).
#pragma once

#include "wns/pdr/step_features.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace wns::pdr {

// One set of values for every log and every wearing (nothing is tuned per
// file; the values were checked against all 14 real walks in tests/data):
//   start_floor_mps2 0.3: a worn or pocketed phone's step peaks are 1-5 m/s^2
//     (the Navigine and Oxford walks), a held device's 0.2-1 (Longmont); a bout
//     has to start with regular peaks above it, which standing, shuffling and
//     handling a device do not give.
//   noise_floor_mps2 0.1: twice the quietest 2 s RMS of the phones' logs
//     (0.05 m/s^2, an iPhone at rest, after the 3 Hz low-pass), ten times the
//     Longmont IMU's at rest (0.01 m/s^2).
//   walk_floor_ratio 0.5: a sinusoidal step signal peaks at 1.41 a_rms, so a
//     step whose peak is a third of the walk's typical one still crosses (the
//     held Longmont device's weak steps peak at 0.15-0.3 m/s^2 in a signal of
//     0.3-0.5 m/s^2 RMS).
//   amplitude_tau_s 2: four steps at 2 Hz, long against one step, short
//     against a change of gait.
//   fill_tolerance 0.15: one interval differs from the next by a median 8 %
//     (Xiaomi walk) to 13 % (Longmont); max_filled_steps 2: three missed steps in
//     a row are no longer a walk whose rhythm is known.
//   fill_energy_ratio 0.5: a standstill of two periods between two steps keeps
//     a third of a step's variance (the half periods on either side), an
//     interval holding one step of half the others' amplitude 62 %.
//   filled_quality 0.5: even odds that a filled interval does not hold exactly
//     one step at the filled time (the front end's length sigma reads 1 - quality).
struct DetectorOptions {
  double min_step_interval_s = 1.0 / 3.0;  ///< 3 Hz
  double max_step_interval_s = 1.0 / 0.8;  ///< 0.8 Hz
  double start_floor_mps2 = 0.3;           ///< floor of the upper threshold outside a confirmed bout
  double noise_floor_mps2 = 0.1;           ///< lowest floor inside a confirmed bout (above the sensor noise)
  double walk_floor_ratio = 0.5;           ///< floor inside a bout relative to the signal's running RMS
  double amplitude_tau_s = 2.0;            ///< time constant of that running RMS
  double peak_ratio = 0.4;                 ///< upper threshold relative to the typical peak
  double valley_ratio = 0.2;               ///< lower threshold below zero, relative to upper
  double peak_average_weight = 0.2;        ///< weight of a new peak in the running peak mean
  double silence_ratio = 1.5;              ///< silence, in last step intervals, before the peak mean decays
  double peak_decay_s = 0.3;               ///< time constant of that decay
  std::size_t steps_to_confirm = 4;        ///< candidates that start a bout
  double max_interval_ratio = 1.8;         ///< regularity: consecutive intervals within this ratio
  double cadence_weight = 0.3;             ///< weight of a new interval in the bout's running cadence
  double fill_tolerance = 0.15;            ///< |interval / n - cadence| relative to the cadence, to fill
  std::size_t max_filled_steps = 2;        ///< at most this many filled steps in one interval (0: no filling)
  double fill_energy_ratio = 0.5;          ///< variance over the interval relative to the bout's step variance
  double filled_quality = 0.5;             ///< quality of a filled step
};

/// Empty when valid, else a message naming the first bad field.
std::string validate(const DetectorOptions& options);

/// One step as the detector releases it.
struct DetectedStep {
  double t_s = 0.0;          ///< time of the step's peak
  double interval_s = 0.0;   ///< time since the previous step of the bout (next step's for the first)
  double heading_rad = 0.0;  ///< integrated heading at t_s (the caller's value)
  StepFeatures features;
  double quality = 1.0;  ///< regularity of the interval, in [0, 1] (filled_quality for a filled step)
  bool first_of_bout = false;
  bool filled = false;  ///< inferred from the cadence (weaker path), not from its own peak
};

struct DetectorCounters {
  std::size_t candidates = 0;
  std::size_t merged = 0;     ///< candidates absorbed by a higher one within min interval
  std::size_t discarded = 0;  ///< candidates of bouts never confirmed
  std::size_t bouts = 0;
  std::size_t filled = 0;  ///< steps released by the weaker path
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
  double amplitude_rms_mps2() const;

 private:
  enum class PeakState { kBelow, kAbove };
  struct Candidate {
    double t_s;
    double height_mps2;
    double heading_rad;
    StepFeatures features;  ///< over the window ending at this candidate
  };

  void on_candidate(const Candidate& c, std::vector<DetectedStep>& out);
  void on_unconfirmed(const Candidate& c, double interval_s, std::vector<DetectedStep>& out);
  void on_confirmed(const Candidate& c, double interval_s, std::vector<DetectedStep>& out);
  std::size_t missed_steps(const Candidate& c, double interval_s) const;
  void note_interval(double interval_s, double variance_m2ps4);
  double bout_silence_s() const;
  void end_bout();
  void release(const Candidate& c, double interval_s, double prev_interval_s, bool first,
               std::vector<DetectedStep>& out);

  DetectorOptions options_;
  DetectorCounters counters_;
  PeakState state_ = PeakState::kBelow;
  double peak_mean_mps2_ = 0.0;
  double mean_square_m2ps4_ = 0.0;    ///< running mean square of the signal
  double cadence_s_ = 0.0;            ///< running mean interval of the confirmed bout
  double step_variance_m2ps4_ = 0.0;  ///< running mean step-window variance of the bout
  double last_candidate_t_s_ = 0.0;
  double last_update_t_s_ = 0.0;
  Candidate current_{};        ///< maximum being tracked in kAbove
  FeatureAccumulator window_;  ///< samples since the last candidate
  bool has_last_ = false;      ///< a candidate exists in the current bout
  Candidate last_{};
  double last_interval_s_ = 0.0;
  bool confirmed_ = false;
  std::vector<Candidate> held_;  ///< candidates of an unconfirmed bout
};

}  // namespace wns::pdr

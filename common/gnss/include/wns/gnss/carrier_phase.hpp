// The carrier phase from one epoch to the next. Per signal (system,
// satellite, band: each satellite's first band) the tracker keeps the last
// epoch's phase while the receiver keeps lock, and gives the time difference
// of the phase when no test finds a cycle slip in between:
//   - loss of lock: the receiver's loss-of-lock indicator (RINEX LLI bit 0;
//     from RXM-RAWX lock times and Android ADR states as ubx.hpp and
//     android_raw.hpp map them), or a change of the half-cycle flag (bit 1);
//   - the Doppler-predicted phase: the difference against the trapezoid of
//     the two epochs' Dopplers, -lambda (D0 + D1) / 2 dt, less the epoch's
//     median of that (a receiver clock step common to every signal), beyond
//     doppler_floor_m + doppler_rate_mps dt;
//   - the geometry-free jump, where the satellite has a phase on a second
//     band at both epochs: |d(phi_1 - phi_2)| beyond
//     geometry_free_floor_m + geometry_free_rate_mps dt (the ionosphere's
//     own change);
//   - the ephemeris: both epochs' satellite states must come from the same
//     one, or their difference carries the change of orbit and clock;
//   - the interval: at most max_interval_s.
// Where both epochs have the second band's phase too, the difference may be
// the ionosphere-free combination of the two bands,
//   d_IF = (f1^2 d1 - f2^2 d2) / (f1^2 - f2^2),
// free of the ionosphere's change (about 1 m an hour on a morning's rising
// ionosphere, which the broadcast model follows only in part), with its noise
// f = sqrt(c1^2 + c2^2) times one band's (about 3 on L1/L2). It is taken when
// its variance is the smaller: 2 f^2 s^2 < 2 s^2 + (r dt)^2, s the phase
// noise and r the rate of the ionosphere the model leaves (on L1/L2 with the
// defaults: intervals beyond about 8 s).
// A slip the tests miss is left to the filter's gate (gnss_only_phase.cpp (T3)).
#pragma once

#include "wns/gnss/measurements.hpp"

#include <map>
#include <optional>
#include <tuple>
#include <vector>

namespace wns::gnss {

struct PhaseTrackerOptions {
  double max_interval_s = 31.0;  ///< a 30 s file's epochs, their time tags off by ms
  double doppler_floor_m = 0.15;
  double doppler_rate_mps = 0.05;       ///< Doppler noise of a few hundredths of a hertz, and its trapezoid's error
  double geometry_free_floor_m = 0.05;  ///< RTKLIB's default slip threshold (thresslip)
  double geometry_free_rate_mps = 0.005;
  // The choice of the ionosphere-free combination (see the header):
  double phase_sigma_m = 0.004;  ///< one epoch's phase noise, s (gnss_only_filter.hpp's a, b at 45 deg)
  double iono_rate_mps = 0.002;  ///< r: 0.1 TECU/min quiet is 0.3 mm/s on L1, ten times that active
};

/// Empty when the options are usable, else what is wrong, naming the field.
std::string validate(const PhaseTrackerOptions& o);

struct PhaseTrackerCounters {
  long differences = 0;
  long loss_of_lock = 0;        ///< LLI bit 0 at this epoch
  long half_cycle_changed = 0;  ///< LLI bit 1 differs between the two epochs
  long doppler_slips = 0;
  long geometry_free_slips = 0;
  long ephemeris_changed = 0;
  long interval_too_long = 0;
};

/// One candidate's first-band phase differenced against the previous epoch.
struct PhaseStep {
  std::size_t candidate = 0;                                      ///< index into the epoch's CandidateSet::satellites
  double delta_m = 0.0;                                           ///< phi(t) - phi(t0), metres
  Eigen::Vector3d r_sat_before_ecef_m = Eigen::Vector3d::Zero();  ///< at t0, from the same ephemeris
  double sat_clock_before_m = 0.0;
  bool ionosphere_free = false;  ///< the two bands' combination (see the header)
  double noise_factor = 1.0;     ///< its noise in units of one band's
};

class PhaseTracker {
 public:
  explicit PhaseTracker(const PhaseTrackerOptions& options = {});
  /// This epoch's differences against the previous epoch given; every epoch is given, in order.
  std::vector<PhaseStep> update(const CandidateSet& cs);
  /// The epoch the last update's differences start at (none before the second epoch).
  std::optional<GpsTime> previous_time() const { return previous_time_; }
  const PhaseTrackerCounters& counters() const { return counters_; }

 private:
  struct Kept {
    GpsTime time;
    double phase_m = 0.0;
    int lli = 0;
    bool has_doppler = false;
    double doppler_hz = 0.0;
    double wavelength_m = 0.0;
    /// The ephemeris the state came from, by content (message, week, toe, issue, clock term): a store that
    /// grows as messages arrive (the gateway's live input) moves its records, so their addresses say nothing.
    std::tuple<int, int, double, double, double> ephemeris{-1, 0, 0.0, 0.0, 0.0};
    Eigen::Vector3d r_sat_ecef_m = Eigen::Vector3d::Zero();
    double sat_clock_m = 0.0;
    bool has_second = false;  ///< a phase on the second band, for the geometry-free test
    Band second_band = Band::kGpsL1;
    double second_phase_m = 0.0;
    double second_frequency_hz = 0.0;
  };
  using Key = std::tuple<char, int, int>;  ///< system, PRN, band
  /// The candidate's phase as kept, nullopt without a first-band phase.
  static std::optional<Kept> kept_of(const Candidate& c, const GpsTime& t);
  /// Which test (a counter) the pair fails, nullptr when it passes every one but the Doppler test.
  long* failed_test(const Kept& before, const Kept& now, double dt_s);

  PhaseTrackerOptions o_;
  std::map<Key, Kept> kept_;
  std::optional<GpsTime> previous_time_;
  std::optional<GpsTime> last_time_;
  PhaseTrackerCounters counters_;
};

}  // namespace wns::gnss

// The GNSS-only filter (wns::nav::GnssOnlyFilter) over receiver epochs, for
// receivers without a wearable: started, and restarted after a gap or a
// receiver clock jump, from a single point solution with fault detection;
// corrected each epoch with every code of every satellite above the mask in
// the single point's measurement model (spp_fde.hpp, point_solver.hpp
// (S1)-(S4): the same troposphere, ionosphere parameters and prior, satellite
// clocks and group delays, code sigmas), the receiver band biases and the
// ionosphere parameters as filter states. An epoch whose satellites all have
// one band keeps the broadcast-model path (filter_epoch.hpp, the filter's
// own code sigma). It gives a
// position on every epoch after the start, with fewer than four satellites
// too. Every epoch's carrier phases go through a PhaseTracker
// (carrier_phase.hpp); a multi-frequency epoch takes their differences
// against the previous epoch (filter.use_phase_differences), a
// single-frequency one does not (its persistent errors are white in the
// broadcast-model path, and the differences would average them away).
#pragma once

#include "wns/gnss/filter_epoch.hpp"
#include "wns/gnss/rinex_nav.hpp"
#include "wns/gnss/rinex_obs.hpp"
#include "wns/gnss/spp_fde.hpp"

#include <wns/nav/gnss_only_filter.hpp>

#include <optional>
#include <string>
#include <vector>

namespace wns::gnss {

struct GnssFilterRunOptions {
  MeasurementOptions measurements;
  SppFdeOptions start;       ///< the single point solutions that start the filter
  FilterEpochOptions epoch;  ///< mask and atmosphere of the filter's measurements
  wns::nav::GnssOnlyOptions filter;
  PhaseTrackerOptions phase;  ///< the slip tests of the phase differences (filter.use_phase_differences)
  /// Also the fixed-interval smoothed solutions (wns/nav/smoother.hpp), each stretch between (re)starts on its own.
  bool smooth = false;
};

struct GnssFilterSolution {
  GpsTime time;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ecef_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_ned_m2 = Eigen::Matrix3d::Zero();
  int satellites_used = 0;    ///< pseudoranges applied at this epoch (0: prediction only)
  bool started_here = false;  ///< the filter (re)started from single point at this epoch
};

struct GnssFilterSummary {
  int epochs = 0;
  int solved = 0;        ///< epochs with a position
  int no_solution = 0;   ///< before the first start, or a restart that found no single point
  int starts = 0;        ///< first start and restarts
  int clock_jumps = 0;   ///< receiver clock steps taken into the clock biases
  int clock_resets = 0;  ///< epochs the receiver declared its clock reset (ObsEpoch::receiver_clock_reset)
  int drift_steps = 0;   ///< receiver oscillator offsets taken into the clock drift
  /// The broadcast-model path's learned noise factors (gnss_only_filter.hpp adapt_noise) after the last epoch.
  double code_noise_scale = 1.0;
  double rate_noise_scale = 1.0;
  int pseudoranges_used = 0;
  int pseudoranges_rejected = 0;
  int rates_used = 0;
  int rates_rejected = 0;
  int phase_used = 0;                  ///< time-differenced carrier phases applied
  int phase_rejected = 0;              ///< excluded by the filter's gate
  PhaseTrackerCounters phase_tracker;  ///< the differences formed, and the slips found, by test
  std::vector<std::string> warnings;   ///< the reasons of every restart, with the epoch time
  std::vector<GnssFilterSolution> solutions;
  std::vector<GnssFilterSolution> smoothed;  ///< with GnssFilterRunOptions::smooth: one per solution, in order
};

class GnssFilterRunner {
 public:
  /// The options must pass wns::nav::validate(options.filter).
  GnssFilterRunner(const NavFile& nav, const GnssFilterRunOptions& options, const Eigen::Vector3d& first_guess_ecef_m);

  void add(const ObsEpoch& epoch);
  const GnssFilterSummary& summary() const { return summary_; }
  /// After the last epoch: smooths the last stretch (GnssFilterRunOptions::smooth; nothing otherwise).
  void finish();
  /// finish(), then the summary.
  GnssFilterSummary take_summary();

 private:
  bool start(const ObsEpoch& epoch, const CandidateSet& cs);
  void record(const GpsTime& t, int used, bool started_here);
  /// Smooths the stretch since its first solution, ending at the last good node, into summary_.smoothed.
  void close_stretch();
  wns::nav::MultiFrequencyEpoch multi_frequency_epoch(const CandidateSet& cs) const;
  wns::nav::GnssOnlyReport single_frequency_update(const ObsEpoch& epoch, const CandidateSet& cs);
  wns::nav::GnssOnlyReport multi_frequency_update(const ObsEpoch& epoch, const CandidateSet& cs,
                                                  const wns::nav::PhaseDifferences* phase);
  /// This epoch's phase differences from the tracker's steps, nullopt when there are none to give.
  std::optional<wns::nav::PhaseDifferences> phase_of(const CandidateSet& cs, const std::vector<PhaseStep>& steps) const;

  const NavFile& nav_;
  GnssFilterRunOptions options_;
  Eigen::Vector3d guess_;
  wns::nav::GnssOnlyFilter filter_;
  PhaseTracker tracker_;
  GnssFilterSummary summary_;
  // Smoothing: the records of the open stretch, its first solution, and its last good node.
  std::vector<wns::nav::VectorSmootherRecord> records_;
  bool stretch_open_ = false;
  std::size_t stretch_first_ = 0;
  Eigen::VectorXd last_x_;
  Eigen::MatrixXd last_p_;
};

GnssFilterSummary run_gnss_filter(const ObsFile& obs, const NavFile& nav, const GnssFilterRunOptions& options);

}  // namespace wns::gnss

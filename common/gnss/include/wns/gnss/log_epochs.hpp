// The epochs of a whole UBX log made ready for the WNS/GPS filter, as
// wns-fuse reads a log and as the GNSS gateway replays one with
// ubx.navigation=whole-log (one code for both, so the two fuse the same
// measurements):
//   - every broadcast ephemeris the log holds, not only those decoded before
//     an epoch (a post-processed log);
//   - the L1 ionosphere from the GPS L1 C/A - L2C code difference (centred
//     mean, iono_dual_frequency.hpp) when the log has L2C, else broadcast
//     Klobuchar when it has the parameters;
//   - a single point fix per epoch with the same corrections and chi-square
//     FDE (receiver clock per system), chained from the previous fix;
//   - the filter's satellites of the epoch (filter_epoch.hpp) at the latest
//     fix up to it: elevations, mask, troposphere and ionosphere there;
//   - the carrier phase of every epoch through a PhaseTracker
//     (carrier_phase.hpp), differenced against the previous epoch, in the
//     epoch's GnssEpoch::phase (with phase_differences).
// An epoch before the first fix, or without a satellite above the mask, is
// not usable.
#pragma once

#include "wns/gnss/carrier_phase.hpp"
#include "wns/gnss/gnss_time.hpp"
#include "wns/gnss/ubx_nav.hpp"

#include <wns/nav/types.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wns::gnss {

struct LogEpochOptions {
  std::string systems = "G";  ///< system letters, e.g. "GE"
  double elevation_mask_deg = 10.0;
  bool phase_differences = true;  ///< the epochs carry their time-differenced carrier phase
  /// One message per bad field, each naming it (prefix.systems, ...).
  std::vector<std::string> validate(const std::string& prefix) const;
};

/// A single point fix of one epoch.
struct LogFix {
  GpsTime time;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  double clock_bias_m = 0.0;  ///< of the first system's clock
};

struct LogEpoch {
  GpsTime time;
  bool has_fix = false;  ///< this epoch's own single point passed
  LogFix fix;
  bool usable = false;        ///< a fix up to it and a satellite above the mask
  wns::nav::GnssEpoch epoch;  ///< for the filter; t_s is the time of week
};

struct LogEpochCounters {
  int spp_failures = 0;  ///< epochs whose single point failed or failed its chi-square test
  int below_mask = 0;    ///< satellites, over the usable epochs
  int without_ionosphere = 0;
  int off_reference_band = 0;  ///< satellites left out of an epoch: no code on their system's band (filter_epoch.hpp)
  int ionosphere_samples = 0;  ///< dual-frequency samples
  int ionosphere_samples_rejected = 0;
  PhaseTrackerCounters phase_tracker;  ///< the differences formed, and the slips found, by test
};

struct LogEpochs {
  std::vector<LogEpoch> epochs;    ///< one per RAWX epoch of the log, in order
  std::vector<std::string> notes;  ///< what was decided and what was missing, for the user
  bool dual_frequency_ionosphere = false;
  LogEpochCounters counters;
};

/// log: a whole decoded log (read_ubx_log); options validated.
LogEpochs prepare_log_epochs(const UbxLog& log, const LogEpochOptions& options);

}  // namespace wns::gnss

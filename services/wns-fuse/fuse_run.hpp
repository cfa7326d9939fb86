// The whole WNS/GPS tightly coupled filter over real files, by the code the
// daemons run: IMU samples through the WNS front end to steps (as the sensor
// gateway's CSV input), UBX RAWX epochs with the broadcast ephemerides from
// SFRBX to satellite measurements (common/gnss log_epochs, as the GNSS
// gateway's ubx.navigation=whole-log), both fed in time order to one
// wearer of the fusion engine (common/fusion, as wns-fusion), which starts
// from the walk; a pose per step and one track point per receiver epoch.
#pragma once

#include "fuse_options.hpp"

#include <wns/fusion/engine.hpp>
#include <wns/gnss/carrier_phase.hpp>
#include <wns/gnss/pos_reader.hpp>
#include <wns/gnss/reference_offset.hpp>
#include <wns/gnss/ubx_nav.hpp>

#include <string>
#include <vector>

namespace wns::fuse {

struct FusePoint {
  wns::gnss::GpsTime time;
  wns::nav::Geodetic position;
  Eigen::Matrix2d covariance_ne_m2 = Eigen::Matrix2d::Zero();
  double protection_level_m = 0.0;  ///< horizontal, at the filter's protection_level_risk
  int satellites = 0;               ///< satellites given to the filter at this epoch
  bool in_outage = false;
  std::size_t node = 0;  ///< the filter's node then: the steps it had taken since it started
};

struct FuseCounters {
  int imu_lines_rejected = 0;
  int imu_samples_dropped = 0;
  int steps = 0;
  int epochs = 0;   ///< receiver epochs fed to the filter
  int updates = 0;  ///< epochs that changed the state
  int measurements_used = 0;
  int measurements_rejected = 0;  ///< by the filter's chi-square gate
  int spp_fixes = 0;
  int spp_failures = 0;
  int below_mask = 0;
  int without_ionosphere = 0;
  int ionosphere_samples_rejected = 0;
  int filter_warnings = 0;
  int phase_used = 0;      ///< carrier phase differences applied
  int phase_rejected = 0;  ///< excluded by their joint gate
  int phase_skipped = 0;   ///< not against the filter's previous epoch, or fewer than 3
  wns::gnss::PhaseTrackerCounters phase_tracker;
};

/// A single point fix with the same corrections, for comparison.
struct SppFix {
  wns::gnss::GpsTime time;
  Eigen::Vector3d r_ecef_m = Eigen::Vector3d::Zero();
  double clock_bias_m = 0.0;
};

struct FuseResult {
  bool ok = false;
  std::string error;
  bool options_error = false;      ///< error is in the filter options, not in the input files
  std::vector<std::string> notes;  ///< what was decided and what was missing, for the user
  wns::gnss::UbxLog ubx;           ///< the decoded log (counters, errors)
  wns::fusion::WalkStart start;
  std::vector<FusePoint> track;
  std::vector<wns::fusion::Pose> poses;    ///< one per step the filter took
  std::vector<wns::fusion::Input> inputs;  ///< the steps and usable epochs the wearer was fed, in time order
  int gps_week = 0;                        ///< of the first receiver epoch (the filter runs on time of week)
  std::vector<SppFix> spp;                 ///< single point with the same corrections, for comparison
  FuseCounters counters;
  double mean_model_step_m = 0.0;         ///< mean step length of the uncorrected step model
  double step_length_correction_m = 0.0;  ///< the filter's final step-length correction (subtracted)
  double gyro_bias_dps = 0.0;
  /// With FuseOptions::smooth: the same track and poses from the smoothed states.
  std::vector<FusePoint> smoothed_track;
  std::vector<wns::fusion::Pose> smoothed_poses;
  std::uint64_t smoother_bytes = 0;  ///< of records spilled to the smoother's file
};

FuseResult run_fuse(const FuseOptions& options);

/// Horizontal error of the track against reference epochs, over all points
/// and over the outage stretch.
struct FuseScore {
  wns::gnss::TrackErrorStats all;
  wns::gnss::TrackErrorStats spp;
  wns::gnss::TrackErrorStats outage;
  double outage_error_at_start_m = 0.0;
  double outage_error_at_end_m = 0.0;
  /// Consistency against the reference, over all points it covers and over the outage:
  /// fraction inside the 95% ellipse of covariance_ne_m2, mean 2-D NEES, fraction within
  /// the protection level.
  struct Consistency {
    int epochs = 0;
    double coverage_95 = 0.0;
    double nees_mean = 0.0;
    double hpl_bound_fraction = 0.0;
    double hpl_median_m = 0.0;
  };
  Consistency consistency;
  Consistency outage_consistency;
};
FuseScore score_fuse(const FuseResult& r, const std::vector<wns::gnss::PosEpoch>& reference);
/// The same for the smoothed track (FuseOptions::smooth).
FuseScore score_smoothed(const FuseResult& r, const std::vector<wns::gnss::PosEpoch>& reference);

/// Where the log's own ionosphere-free code ranges, of every system with a
/// pair (G, E, C), put the receiver against the reference: its constant
/// offset (reference_offset.hpp). A reference built on wrong base
/// coordinates shows here as metres that no estimator can remove.
wns::gnss::ReferenceOffset reference_check(const FuseResult& r, const std::vector<wns::gnss::PosEpoch>& reference);

}  // namespace wns::fuse

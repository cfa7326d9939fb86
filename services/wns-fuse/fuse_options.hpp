// Options of a wns-fuse run: inputs, the outage experiment and the filter
// tuning for a handheld receiver and IMU, parsed (service::CliSpec and the
// config registry) and validated in one place.
#pragma once

#include <wns/fusion/handheld.hpp>
#include <wns/fusion/walk_start.hpp>
#include <wns/nav/filter.hpp>

#include <optional>
#include <string>

namespace wns::fuse {

struct Outage {
  bool enabled = false;
  double start_s = 0.0;  ///< seconds after the first RAWX epoch
  double duration_s = 0.0;
  int satellites_kept = 0;  ///< the highest ones at the start of the stretch are kept
};

struct FuseOptions {
  std::string ubx_path;
  std::string imu_path;
  std::string imu_format = "longmont-imu";
  /// Added to the reader's IMU times once on GPS time; unset: the format's
  /// own (wns::pdr::io::default_time_offset_s: -18 s for longmont-imu, whose
  /// imu_1730_sf.csv holds GPS time written as Unix time). The sensor
  /// gateway's csv.time_offset_s is the same.
  std::optional<double> imu_time_offset_s;
  std::string out_path;
  std::string poses_path;       ///< a pose per step as wns-echo's JSON lines; empty when none
  std::string reference_path;   ///< RTKLIB .pos, Q = 1 epochs are the truth; empty when none
  std::string systems = "GEC";  ///< every system the log path takes (G, E, C); --systems narrows it
  Outage outage;
  double elevation_mask_deg = 10.0;
  wns::fusion::WalkStartOptions walk_start;  ///< the start from the data, as wns-fusion's wearers start
  double weinberg_k = 0.48;
  bool smooth = false;             ///< also the fixed-interval smoothed track (wns/nav/smoother.hpp)
  std::string smoother_directory;  ///< where its records are spilled (empty: $TMPDIR or /tmp)
  wns::nav::FilterOptions filter;  ///< the best variant with the handheld tuning below
};

/// The tuning used on real data (kExactStep, kInterpolateNextStep, multipath
/// states): common/fusion's, which wns-fusion takes with filter.tuning=handheld.
using wns::fusion::handheld_filter_options;

/// Parses argv (the shared command line: every option is a config key).
/// nullopt with exit_status set when the tool should leave (0 after --help
/// or --version; 2 or 3 for a bad command line or configuration, the reason
/// printed naming the flag or key).
std::optional<FuseOptions> parse_fuse_options(int argc, char** argv, int& exit_status);

}  // namespace wns::fuse

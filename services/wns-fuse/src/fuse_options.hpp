// Options of a wns-fuse run: inputs, the outage experiment and the filter
// tuning for a handheld receiver and IMU, parsed and validated in one place.
#pragma once

#include <wns/nav/filter.hpp>

#include <optional>
#include <string>

namespace wns::fuse {

struct Outage {
  bool enabled = false;
  double start_s = 0.0;     ///< seconds after the first RAWX epoch
  double duration_s = 0.0;
  int satellites_kept = 0;  ///< the highest ones at the start of the stretch are kept
};

struct FuseOptions {
  std::string ubx_path;
  std::string imu_path;
  std::string imu_format = "longmont-imu";
  /// Added to the reader's IMU times. The longmont-imu reader converts Unix to
  /// GPS time (+18 s), but imu_1730_sf.csv already holds GPS time (heading
  /// against the RTK course: 18.5 s off with the conversion), so -18 s.
  double imu_time_offset_s = -18.0;
  std::string out_path;
  std::string reference_path;  ///< RTKLIB .pos, Q = 1 epochs are the truth; empty when none
  std::string systems = "G";
  Outage outage;
  double elevation_mask_deg = 10.0;
  double start_window_s = 10.0;     ///< fixes averaged for the start point, before the first step
  double course_window_s = 6.0;     ///< the course is taken from the start point to the fixes this long after the first step
  double weinberg_k = 0.48;
  wns::nav::FilterOptions filter;   ///< the best variant with the handheld tuning below
};

/// The tuning used on real data (kExactStep, kInterpolateNextStep, multipath states).
wns::nav::FilterOptions handheld_filter_options();

/// Parses argv; nullopt with a message naming the option on error (empty message for --help).
std::optional<FuseOptions> parse_fuse_options(int argc, char** argv, std::string& error);
std::string fuse_usage();

}  // namespace wns::fuse

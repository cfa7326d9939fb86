// Readers of the IMU log formats the front end is checked on. A line that
// does not parse is reported with its number and skipped; reading goes on.
//
// Formats (times become seconds, accelerations m/s^2, rates rad/s):
//   navigine      first line "true_steps mean_step_length_m", then
//                 "t_ms ax ay az" (m/s^2). Phones deliver samples in batches
//                 that share one stamp; a batch is spread evenly over the
//                 interval since the previous stamp.
//   oxford        "t_ns,ax,ay,az,steps_algo,steps_truth,steps_hw" (m/s^2);
//                 the true count is the last steps_truth value.
//   longmont-imu  "unix_s,ax,ay,az,gx,gy,gz,..." accel in g, gyro in rad/s;
//                 Unix time (UTC) becomes GPS week and time of week with the
//                 leap seconds in force (common/gnss gnss_time's table); a
//                 time that is not a Unix time from 1980-01-06 on is reported.
//   generic       "t_s,ax,ay,az[,gx,gy,gz]" in s, m/s^2, rad/s; lines
//                 starting with '#' and a header line starting with "t_s"
//                 are skipped.
// Fields are separated by one comma or semicolon (spaces around it allowed)
// or by spaces and tabs; an empty field is reported, never skipped (it would
// shift the columns).
#pragma once

#include "wns/pdr/imu_sample.hpp"

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace wns::pdr::io {

enum class ImuFormat { kNavigine, kOxford, kLongmontImu, kGeneric };

/// "navigine", "oxford", "longmont-imu", "generic"; false if unknown.
bool parse_format(const std::string& name, ImuFormat& format);

struct LineIssue {
  std::size_t line = 0;  ///< 1-based line number in the file
  std::string message;
};

/// Formats whose times are absolute (longmont-imu: Unix time): the reader
/// gives each sample its GPS week. The others hold a time of week or a
/// device clock, and their week has to come from elsewhere (configuration).
bool has_absolute_time(ImuFormat format);

/// How the reader puts a file's times on GPS time.
struct ImuTimeOptions {
  /// Seconds added to every sample time once it is on GPS time (absolute
  /// formats: before the week is split off, so the week follows).
  double offset_s = 0.0;
};

/// The offset a format's files take unless the user gives one: -18 s for
/// longmont-imu, 0 for the others. The published imu_1730_sf.csv of the
/// Longmont walk writes GPS time as if it were Unix time: converted as UTC
/// (+18 s) its heading lags the RTK track's course by 18.5 s, so the
/// conversion's leap seconds are taken off again. wns-fuse and the sensor
/// gateway both start from this default.
double default_time_offset_s(ImuFormat format);

struct ImuLog {
  std::vector<ImuSample> samples;
  std::vector<std::size_t> lines;  ///< source line of each sample
  std::vector<int> gps_weeks;      ///< GPS week of each sample (formats with absolute time; empty otherwise)
  std::vector<LineIssue> issues;
  bool has_true_steps = false;
  double true_steps = 0.0;
  bool has_true_mean_step_length = false;
  double true_mean_step_length_m = 0.0;
};

ImuLog read_imu_log(std::istream& in, ImuFormat format, const ImuTimeOptions& time = ImuTimeOptions());
/// Returns false (and sets error) only if the file cannot be opened.
bool read_imu_file(const std::string& path, ImuFormat format, ImuLog& log, std::string& error,
                   const ImuTimeOptions& time = ImuTimeOptions());

/// GPS time of week of a Unix time (UTC), leap seconds from common/gnss's table.
double unix_to_gps_tow_s(double unix_s);

}  // namespace wns::pdr::io

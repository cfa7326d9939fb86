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
//                 t_s becomes GPS time of week (GPS = Unix - 315964800 + 18).
//   generic       "t_s,ax,ay,az[,gx,gy,gz]" in s, m/s^2, rad/s; lines
//                 starting with '#' and a header line starting with "t_s"
//                 are skipped. Separators: comma, semicolon, space or tab.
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

struct ImuLog {
  std::vector<ImuSample> samples;
  std::vector<std::size_t> lines;  ///< source line of each sample
  std::vector<LineIssue> issues;
  bool has_true_steps = false;
  double true_steps = 0.0;
  bool has_true_mean_step_length = false;
  double true_mean_step_length_m = 0.0;
};

ImuLog read_imu_log(std::istream& in, ImuFormat format);
/// Returns false (and sets error) only if the file cannot be opened.
bool read_imu_file(const std::string& path, ImuFormat format, ImuLog& log, std::string& error);

constexpr double kUnixToGpsOffset_s = 315964800.0;
constexpr double kGpsUtcLeapSeconds_s = 18.0;
constexpr double kSecondsPerWeek_s = 604800.0;
/// GPS time of week from Unix time (leap seconds as of 2017 onward).
double unix_to_gps_tow_s(double unix_s);

}  // namespace wns::pdr::io

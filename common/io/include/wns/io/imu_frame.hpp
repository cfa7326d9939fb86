// What every input source delivers: one batch of IMU samples from one
// wearable device, already checked (finite values, strictly increasing
// times). Units are those of wns::pdr::ImuSample: t_s seconds, accel m/s^2
// and gyro rad/s in the sensor frame.
#pragma once

#include "wns/pdr/imu_sample.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wns::io {

/// Clock of ImuFrame::samples[i].t_s (see idl/wearable_imu.proto).
enum class TimeBase {
  kGpsTimeOfWeek,    ///< GPS time of week, s
  kDeviceMonotonic,  ///< device clock plus the device's offset, s
};

constexpr std::size_t kMaxDeviceIdChars = 64;
/// 1 to 64 characters of A-Z a-z 0-9 . _ : - (the wire contract's rule).
bool is_valid_device_id(const std::string& id);

struct ImuFrame {
  std::string device_id;
  std::uint64_t sequence = 0;  ///< per device, +1 per batch
  std::vector<wns::pdr::ImuSample> samples;
  TimeBase time_base = TimeBase::kGpsTimeOfWeek;
  /// GPS week of the samples when the source knows it (a file or line
  /// format with absolute times, longmont-imu); -1 when it does not, and the
  /// gateway stamps its configured week. A frame never spans two weeks.
  int gps_week = -1;
};

}  // namespace wns::io

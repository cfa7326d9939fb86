// The checks every sample stream passes before delivery, shared by the
// protobuf decoder and the CSV paths. Nothing is repaired: a failing sample
// rejects its frame (or line).
#pragma once

#include "wns/pdr/imu_sample.hpp"

#include <string>
#include <vector>

namespace wns::io {

/// True if time, accel and (when present) gyro are all finite.
bool is_finite_sample(const wns::pdr::ImuSample& s);

/// Empty if all samples are finite and strictly increasing in time; else
/// names the first bad sample, e.g. "sample 3: t_s 12.5 not after 12.6".
/// Sets *non_finite to tell the two failures apart.
std::string check_samples(const std::vector<wns::pdr::ImuSample>& samples, bool* non_finite);

}  // namespace wns::io

// Writes ImuFrames as delimited ImuBatch frames (for simulated devices and
// tests). Values are written as given, NaN included, so tests can build
// bad frames; the gateway's decoder is where they are rejected.
#pragma once

#include "wns/io/imu_frame.hpp"

#include <cstdint>
#include <string>

namespace wns::io {

/// Base-128 varint, least significant group first.
void append_varint(std::string& out, std::uint64_t value);

/// Length prefix + payload.
std::string delimit(const std::string& payload);

/// Serialized ImuBatch (no prefix). Accel and gyro are sent as float.
/// time_offset_s is written as 0: t_s already holds the final time.
std::string serialize_batch(const ImuFrame& frame);

/// delimit(serialize_batch(frame)).
std::string encode_frame(const ImuFrame& frame);

}  // namespace wns::io

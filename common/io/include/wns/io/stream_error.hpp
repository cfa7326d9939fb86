// Why an input was rejected, where, and the counters every source keeps.
#pragma once

#include "wns/io/imu_frame.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace wns::io {

enum class ErrorKind {
  kMalformedLength,  ///< length prefix not a 32-bit varint, or overruns a valid frame
  kOversize,         ///< length prefix exceeds the configured maximum
  kParseFailure,     ///< payload is not a serialized ImuBatch
  kMissingField,     ///< empty device id, no time base, no samples, partial gyro
  kNonFinite,        ///< NaN or infinite time, accel or gyro
  kTimeOrder,        ///< sample times not strictly increasing
  kTruncated,        ///< stream ended inside a frame or line
  kBadCsvLine,       ///< text line that is not a sample of the format
  kTransport,        ///< open, read, connect or accept failed (not a rejection)
};
constexpr std::size_t kErrorKindCount = 9;

/// "malformed_length", "oversize", ... (stable names for logs and status).
const char* to_string(ErrorKind kind);

struct StreamError {
  ErrorKind kind = ErrorKind::kParseFailure;
  std::string place;    ///< e.g. "tcp 127.0.0.1:5000 frame 17"
  std::string message;  ///< e.g. "length 900000 exceeds 65536"
  /// "tcp 127.0.0.1:5000 frame 17: length 900000 exceeds 65536"
  std::string text() const { return place + ": " + message; }
};

struct SourceCounters {
  std::uint64_t frames = 0;                             ///< valid frames delivered
  std::uint64_t samples = 0;                            ///< samples in those frames
  std::uint64_t bytes = 0;                              ///< bytes received (datagrams, stream reads, file)
  std::uint64_t bytes_discarded = 0;                    ///< bytes skipped while resynchronizing
  std::uint64_t connections = 0;                        ///< TCP connections made or accepted
  std::uint64_t reconnects = 0;                         ///< TCP client connections after the first
  std::array<std::uint64_t, kErrorKindCount> errors{};  ///< by ErrorKind

  std::uint64_t count(ErrorKind kind) const { return errors[static_cast<std::size_t>(kind)]; }
  /// All data rejections (every kind except kTransport).
  std::uint64_t rejected() const;
};

/// Callbacks of a source, called on the thread running its io_context.
struct Handlers {
  std::function<void(const ImuFrame&)> on_frame;
  std::function<void(const StreamError&)> on_error;  ///< optional
  std::function<void()> on_end;                      ///< optional: replay done, serial closed
};

}  // namespace wns::io

// The sample checks and batching of the two CSV paths, the line decoder (a
// stream) and the replay (a file): a sample that is not finite, or does not
// come after the last one taken, is rejected; the others fill frames of
// batch_size samples, a frame never spanning two GPS weeks. Times are
// compared continuous across weeks (week * seconds per week + t_s) for the
// formats with absolute times.
#pragma once

#include "wns/io/imu_frame.hpp"
#include "wns/io/stream_error.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace wns::io {

class CsvBatcher {
 public:
  /// Takes each closed frame (never empty) and the time of its last sample,
  /// continuous across weeks.
  using Sink = std::function<void(const ImuFrame& frame, double last_s)>;

  /// batch_size: samples per frame, at least 1.
  CsvBatcher(const std::string& device_id, TimeBase time_base, std::size_t batch_size);

  /// Adds sample s of GPS week `week` (-1: unknown), closing frames into sink;
  /// false, with the kind and the message of the rejection, when it is not taken.
  bool add(const wns::pdr::ImuSample& s, int week, const Sink& sink, ErrorKind& kind, std::string& message);
  /// Closes the partial frame into sink, if it holds a sample.
  void flush(const Sink& sink);
  /// The time of the first sample taken, continuous across weeks; 0 before one.
  double first_s() const { return first_s_; }

 private:
  ImuFrame frame_;
  std::size_t batch_size_;
  bool has_last_ = false;
  double first_s_ = 0.0;
  double last_s_ = 0.0;    ///< continuous across weeks
  double last_t_s_ = 0.0;  ///< as read
};

}  // namespace wns::io

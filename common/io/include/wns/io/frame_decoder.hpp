// Streaming decoder of varint-length-delimited ImuBatch frames (see
// idl/wearable_imu.proto). Bytes may arrive in any chunking; each complete,
// valid frame goes to the outlet as soon as its last byte arrives.
//
// Damage handling:
//  - a frame that parses but fails the checks (missing field, non-finite
//    value, time order) is skipped whole: its framing was sound;
//  - a bad length prefix (malformed, oversize) or a payload that does not
//    parse means the framing cannot be trusted: the decoder drops one byte
//    and searches byte by byte for the next frame that parses and passes the
//    checks. While searching, further failures are not counted again (one
//    rejection per damaged region); the skipped bytes are counted as
//    discarded. The search assumes encoders write fields in field-number
//    order (as protobuf's own do): a candidate payload must start with a
//    tag of ImuBatch;
//  - while a frame's claimed length is not yet all buffered, the bytes after
//    its prefix are searched the same way: if a complete valid frame starts
//    there, the claim was corrupt (rejected as a malformed length) and
//    decoding goes on from that frame, so a bad length does not hold back
//    the good frames behind it.
#pragma once

#include "wns/io/outlet.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wns::io {

constexpr std::size_t kDefaultMaxFrameBytes = 65536;

class FrameDecoder {
 public:
  /// place prefixes every error, e.g. "tcp 127.0.0.1:5000".
  FrameDecoder(std::string place, std::size_t max_frame_bytes, Outlet& outlet);

  void feed(const std::uint8_t* data, std::size_t size);
  void feed(const std::string& bytes);
  /// End of the stream: decodes what the buffer still holds, reports an
  /// incomplete last frame as truncated, and empties the buffer.
  void finish();
  /// Starts a new stream (e.g. next datagram or connection) named place.
  void reset(std::string place);

  std::size_t buffered_bytes() const { return buffer_.size() - start_; }

 private:
  enum class Step { kNeedMore, kDelivered, kSkippedFrame, kBadFraming };
  struct Candidate {
    Step step;
    std::size_t frame_bytes;  ///< prefix + payload; kNeedMore: bytes needed to go on
    ErrorKind kind;
    std::string message;
  };
  struct Pending {
    std::uint64_t offset;      ///< stream offset of the candidate
    std::uint64_t needed_end;  ///< stream offset its next check needs
  };
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  /// speculative: check only (no delivery), and require a plausible first tag.
  Candidate try_at(std::size_t index, bool speculative);
  void decode(bool at_end);
  void start_scan(std::size_t index);
  /// Buffer index of the lowest candidate from the scan origin on that
  /// decodes now, or kNone; keeps candidates that need more bytes.
  std::size_t find_decodable(bool at_end);
  void deliver_at(std::size_t index);
  void reject(ErrorKind kind, const std::string& message);
  void discard_to(std::size_t index);
  void compact();

  std::string place_;
  std::size_t max_frame_bytes_;
  Outlet& outlet_;
  std::string buffer_;
  std::size_t start_ = 0;          ///< first unconsumed byte in buffer_
  std::uint64_t base_ = 0;         ///< stream offset of buffer_[0]
  std::uint64_t frame_index_ = 0;  ///< frames finished (delivered or rejected)
  bool searching_ = false;
  std::uint64_t scan_origin_ = 0;    ///< first offset of the current scan
  std::uint64_t scanned_until_ = 0;  ///< offsets below were tried
  std::vector<Pending> pending_;     ///< tried, awaiting bytes (by offset)
};

}  // namespace wns::io

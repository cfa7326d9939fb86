#include "wns/io/frame_decoder.hpp"

#include "batch_conversion.hpp"
#include "wearable_imu.pb.h"

#include <algorithm>

namespace wns::io {
namespace {

// First byte of a payload written in field order by any protobuf encoder:
// the tag of one of ImuBatch's fields with its wire type. Used only while
// searching, to avoid parsing every byte offset of a damaged region.
bool is_plausible_first_tag(unsigned char b) {
  return b == 0x0A || b == 0x10 || b == 0x18 || b == 0x21 || b == 0x2A;
}

}  // namespace

FrameDecoder::FrameDecoder(std::string place, std::size_t max_frame_bytes, Outlet& outlet)
    : place_(std::move(place)), max_frame_bytes_(max_frame_bytes), outlet_(outlet) {}

void FrameDecoder::feed(const std::string& bytes) {
  feed(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

void FrameDecoder::feed(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  buffer_.append(reinterpret_cast<const char*>(data), size);
  decode(false);
}

void FrameDecoder::finish() {
  decode(true);
  base_ += buffer_.size();
  buffer_.clear();
  start_ = 0;
  pending_.clear();
  searching_ = false;
}

void FrameDecoder::reset(std::string place) {
  buffer_.clear();
  start_ = 0;
  base_ = 0;
  pending_.clear();
  scanned_until_ = 0;
  searching_ = false;
  frame_index_ = 0;
  place_ = std::move(place);
}

void FrameDecoder::reject(ErrorKind kind, const std::string& message) {
  outlet_.error({kind, place_ + " frame " + std::to_string(frame_index_ + 1), message});
}

void FrameDecoder::discard_to(std::size_t index) {
  if (index <= start_) return;
  outlet_.bytes_discarded(index - start_);
  start_ = index;
}

FrameDecoder::Candidate FrameDecoder::try_at(std::size_t i, bool deliver) {
  const std::size_t size = buffer_.size();
  std::uint64_t length = 0;
  std::size_t prefix = 0;
  for (;; ++prefix) {
    if (i + prefix >= size) return {Step::kNeedMore, 0, ErrorKind::kTruncated, "stream ended inside a length prefix"};
    const auto b = static_cast<unsigned char>(buffer_[i + prefix]);
    if (prefix == 4 && (b & 0xF0) != 0)
      return {Step::kBadFraming, 0, ErrorKind::kMalformedLength, "length prefix does not fit in 32 bits"};
    length |= static_cast<std::uint64_t>(b & 0x7F) << (7 * prefix);
    if ((b & 0x80) == 0) break;
  }
  ++prefix;
  if (length > max_frame_bytes_)
    return {Step::kBadFraming, 0, ErrorKind::kOversize,
            "length " + std::to_string(length) + " exceeds " + std::to_string(max_frame_bytes_)};
  const std::size_t frame_bytes = prefix + static_cast<std::size_t>(length);
  if (size - i < frame_bytes)
    return {Step::kNeedMore, frame_bytes, ErrorKind::kTruncated,
            "stream ended " + std::to_string(size - i) + " bytes into a frame of " + std::to_string(frame_bytes)};
  const char* payload = buffer_.data() + i + prefix;
  if (searching_ && length > 0 && !is_plausible_first_tag(static_cast<unsigned char>(payload[0])))
    return {Step::kBadFraming, frame_bytes, ErrorKind::kParseFailure, "payload is not an ImuBatch"};
  wearable::ImuBatch batch;
  if (!batch.ParseFromArray(payload, static_cast<int>(length)))
    return {Step::kBadFraming, frame_bytes, ErrorKind::kParseFailure,
            "payload of " + std::to_string(length) + " bytes is not an ImuBatch"};
  ImuFrame frame;
  ErrorKind kind = ErrorKind::kParseFailure;
  std::string message;
  if (!to_frame(batch, frame, kind, message)) return {Step::kSkippedFrame, frame_bytes, kind, message};
  if (deliver) outlet_.frame(frame);
  return {Step::kDelivered, frame_bytes, kind, message};
}

void FrameDecoder::decode(bool at_end) {
  while (start_ < buffer_.size()) {
    if (searching_) {
      if (!search(at_end)) break;
      continue;
    }
    const Candidate c = try_at(start_, true);
    if (c.step == Step::kNeedMore && !at_end) break;
    if (c.step == Step::kDelivered || c.step == Step::kSkippedFrame) {
      if (c.step == Step::kSkippedFrame) reject(c.kind, c.message);
      start_ += c.frame_bytes;
      ++frame_index_;
      continue;
    }
    // Framing lost (or truncated at the end): one rejection, then search.
    reject(c.kind, c.message);
    ++frame_index_;
    discard_to(start_ + 1);
    searching_ = true;
    pending_.clear();
    scanned_until_ = base_ + start_;
  }
  compact();
}

bool FrameDecoder::search(bool at_end) {
  // Candidates that needed more bytes are retried first (in stream order),
  // then offsets not yet looked at.
  std::vector<std::uint64_t> still_pending;
  auto accept = [&](std::size_t index) {
    discard_to(index);
    searching_ = false;
    pending_.clear();
    const Candidate c = try_at(start_, true);
    start_ += c.frame_bytes;
    ++frame_index_;
  };
  for (const std::uint64_t pos : pending_) {
    if (pos < base_ + start_) continue;
    const std::size_t index = static_cast<std::size_t>(pos - base_);
    const Candidate c = try_at(index, false);
    if (c.step == Step::kDelivered) {
      accept(index);
      return true;
    }
    if (c.step == Step::kNeedMore && !at_end) still_pending.push_back(pos);
  }
  std::uint64_t pos = std::max(scanned_until_, base_ + start_);
  for (; pos < base_ + buffer_.size(); ++pos) {
    const std::size_t index = static_cast<std::size_t>(pos - base_);
    const Candidate c = try_at(index, false);
    if (c.step == Step::kDelivered) {
      accept(index);
      return true;
    }
    if (c.step == Step::kNeedMore && !at_end) still_pending.push_back(pos);
  }
  scanned_until_ = pos;
  pending_ = std::move(still_pending);
  // Keep bytes from the first candidate that may still decode; drop the rest.
  discard_to(pending_.empty() ? buffer_.size() : static_cast<std::size_t>(pending_.front() - base_));
  return false;
}

void FrameDecoder::compact() {
  if (start_ == 0) return;
  if (start_ < 4096 && start_ < buffer_.size() / 2) return;
  buffer_.erase(0, start_);
  base_ += start_;
  start_ = 0;
}

}  // namespace wns::io

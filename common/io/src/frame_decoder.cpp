#include "wns/io/frame_decoder.hpp"

#include "batch_conversion.hpp"
#include "wearable_imu.pb.h"

#include <algorithm>

namespace wns::io {
namespace {

// First byte of a payload written in field order by any protobuf encoder:
// the tag of one of ImuBatch's fields with its wire type. Used only while
// searching, to avoid parsing every byte offset of a damaged region.
bool is_plausible_first_tag(unsigned char b) { return b == 0x0A || b == 0x10 || b == 0x18 || b == 0x21 || b == 0x2A; }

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
  base_ += buffer_.size();
  buffer_.clear();
  start_ = 0;
  pending_.clear();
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

FrameDecoder::Candidate FrameDecoder::try_at(std::size_t i, bool speculative) {
  const std::size_t size = buffer_.size();
  std::uint64_t length = 0;
  std::size_t prefix = 0;
  for (;; ++prefix) {
    if (i + prefix >= size)
      return {Step::kNeedMore, prefix + 1, ErrorKind::kTruncated, "stream ended inside a length prefix"};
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
  if (speculative && length > 0 && !is_plausible_first_tag(static_cast<unsigned char>(payload[0])))
    return {Step::kBadFraming, frame_bytes, ErrorKind::kParseFailure, "payload is not an ImuBatch"};
  wearable::ImuBatch batch;
  if (!batch.ParseFromArray(payload, static_cast<int>(length)))
    return {Step::kBadFraming, frame_bytes, ErrorKind::kParseFailure,
            "payload of " + std::to_string(length) + " bytes is not an ImuBatch"};
  ImuFrame frame;
  ErrorKind kind = ErrorKind::kParseFailure;
  std::string message;
  if (!to_frame(batch, frame, kind, message)) return {Step::kSkippedFrame, frame_bytes, kind, message};
  if (!speculative) outlet_.frame(frame);
  return {Step::kDelivered, frame_bytes, kind, message};
}

void FrameDecoder::decode(bool at_end) {
  while (start_ < buffer_.size()) {
    if (searching_) {
      const std::size_t found = find_decodable(at_end);
      if (found == kNone) {
        // Keep bytes from the first candidate that may still decode.
        discard_to(pending_.empty() ? buffer_.size() : static_cast<std::size_t>(pending_.front().offset - base_));
        break;
      }
      discard_to(found);
      searching_ = false;
      deliver_at(found);
      continue;
    }
    const Candidate c = try_at(start_, false);
    if (c.step == Step::kDelivered || c.step == Step::kSkippedFrame) {
      if (c.step == Step::kSkippedFrame) reject(c.kind, c.message);
      start_ += c.frame_bytes;
      ++frame_index_;
      continue;
    }
    if (c.step == Step::kNeedMore && !at_end) {
      // Look past the claimed length for a frame that already decodes.
      if (scan_origin_ != base_ + start_ + 1) start_scan(start_ + 1);
      const std::size_t found = find_decodable(false);
      if (found == kNone) break;
      reject(ErrorKind::kMalformedLength,
             "claimed length overruns the valid frame " + std::to_string(found - start_) + " bytes later");
      ++frame_index_;
      discard_to(found);
      deliver_at(found);
      continue;
    }
    // Framing lost (or the stream ended inside a frame): one rejection, then search.
    reject(c.kind, c.message);
    ++frame_index_;
    discard_to(start_ + 1);
    searching_ = true;
    start_scan(start_);
  }
  compact();
}

void FrameDecoder::start_scan(std::size_t index) {
  scan_origin_ = base_ + index;
  scanned_until_ = scan_origin_;
  pending_.clear();
}

std::size_t FrameDecoder::find_decodable(bool at_end) {
  const std::uint64_t end = base_ + buffer_.size();
  std::vector<Pending> still;
  auto examine = [&](std::uint64_t offset) {
    const Candidate c = try_at(static_cast<std::size_t>(offset - base_), true);
    if (c.step == Step::kDelivered) return true;
    if (c.step == Step::kNeedMore && !at_end) still.push_back({offset, offset + c.frame_bytes});
    return false;
  };
  for (const Pending& p : pending_) {
    if (p.offset < base_ + start_) continue;
    if (p.needed_end > end && !at_end) {
      still.push_back(p);
      continue;
    }
    if (examine(p.offset)) return static_cast<std::size_t>(p.offset - base_);
  }
  for (std::uint64_t offset = std::max(scanned_until_, base_ + start_); offset < end; ++offset) {
    scanned_until_ = offset + 1;
    if (examine(offset)) return static_cast<std::size_t>(offset - base_);
  }
  pending_ = std::move(still);
  return kNone;
}

void FrameDecoder::deliver_at(std::size_t index) {
  const Candidate c = try_at(index, false);
  start_ = index + c.frame_bytes;
  ++frame_index_;
  pending_.clear();
  scan_origin_ = 0;
}

void FrameDecoder::compact() {
  if (start_ == 0) return;
  if (start_ < 4096 && start_ < buffer_.size() / 2) return;
  buffer_.erase(0, start_);
  base_ += start_;
  start_ = 0;
}

}  // namespace wns::io

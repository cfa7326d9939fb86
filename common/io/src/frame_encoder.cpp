#include "wns/io/frame_encoder.hpp"

#include "batch_conversion.hpp"

namespace wns::io {

void append_varint(std::string& out, std::uint64_t value) {
  while (value >= 0x80) {
    out.push_back(static_cast<char>((value & 0x7F) | 0x80));
    value >>= 7;
  }
  out.push_back(static_cast<char>(value));
}

std::string delimit(const std::string& payload) {
  std::string out;
  append_varint(out, payload.size());
  out += payload;
  return out;
}

std::string serialize_batch(const ImuFrame& frame) {
  wearable::ImuBatch batch;
  to_batch(frame, batch);
  return batch.SerializeAsString();
}

std::string encode_frame(const ImuFrame& frame) { return delimit(serialize_batch(frame)); }

}  // namespace wns::io

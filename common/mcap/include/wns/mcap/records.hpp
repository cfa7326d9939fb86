// MCAP records (https://mcap.dev/spec, format version 0): opcodes, the
// records this library reads and writes, and the error every reader and
// writer function throws. Times are nanoseconds (any epoch; ours: Unix).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace wns::mcap {

/// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n', at the start and at the end of a file.
constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr std::size_t kMagicSize = sizeof(kMagic);
/// opcode (1) + length (8)
constexpr std::size_t kRecordPrefixSize = 9;
/// Footer: opcode, length, summary_start, summary_offset_start, summary_crc.
constexpr std::size_t kFooterRecordSize = kRecordPrefixSize + 8 + 8 + 4;

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
/// "Header", "Chunk", ... or "unknown".
const char* opcode_name(std::uint8_t opcode);

struct Schema {
  std::uint16_t id = 0;
  std::string name;      ///< e.g. wns::msg::NavPose
  std::string encoding;  ///< e.g. omgidl
  std::string data;      ///< e.g. the IDL text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  ///< e.g. cdr
  std::map<std::string, std::string> metadata;
};

/// A message whose bytes live in the reader's buffer (valid during the callback).
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct ChunkIndex {
  std::uint64_t message_start_time_ns = 0;
  std::uint64_t message_end_time_ns = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

/// What went wrong, for callers (and tests) that tell the kinds apart.
enum class ErrorKind {
  kIo,           ///< cannot open, read, write or rename
  kTruncated,    ///< the file ends inside a record, or has no footer
  kBadMagic,     ///< the first or last 8 bytes are not the MCAP magic
  kBadCrc,       ///< a chunk, data section or summary CRC does not match
  kBadLength,    ///< a length field runs past its record or the file
  kBadRecord,    ///< a record out of place, an unknown channel, a bad field
  kUnsupported,  ///< an unknown compression
};
const char* error_kind_name(ErrorKind kind);

class McapError : public std::runtime_error {
 public:
  /// system_error: the errno of a failed system call (kIo), 0 for anything else.
  McapError(ErrorKind kind, const std::string& what, int system_error = 0)
      : std::runtime_error(what), kind_(kind), system_error_(system_error) {}
  ErrorKind kind() const { return kind_; }
  int system_error() const { return system_error_; }

 private:
  ErrorKind kind_;
  int system_error_;
};

}  // namespace wns::mcap

// Writes an MCAP file: magic and header, schemas and channels in the data
// section, messages in chunks (zstd, lz4 or none) each followed by its
// message indexes, then DataEnd with the data section CRC, the summary
// (schemas, channels, statistics, chunk indexes), the summary offsets and
// the footer. The file is written under a temporary name and renamed to its
// final name on close, so a file under the final name is always complete;
// after a crash the temporary file still holds every chunk written so far
// (see recover.hpp). A write that fails (a full disk) leaves the file cut
// back to its last complete record and throws McapError; the open chunk
// stays in memory, to be written again or discarded, and close() leaves a
// file whose summary cannot be written under the temporary name, ending with
// its last complete chunk.
#pragma once

#include "wns/mcap/compression.hpp"
#include "wns/mcap/records.hpp"

#include <map>
#include <string>
#include <vector>

namespace wns::mcap {

struct WriterOptions {
  Compression compression = Compression::kZstd;
  std::size_t chunk_size_bytes = 1U << 20;  ///< a chunk is closed once its records reach this size
  int zstd_level = 3;
  std::string profile;  ///< the Header's profile ("" for none)
  std::string library = "wns-mcap 0.1";
  std::string temp_suffix = ".part";  ///< written as path + temp_suffix until close ("" writes in place)
};

class Writer {
 public:
  /// Opens path + temp_suffix and writes the magic and the header; throws McapError.
  Writer(const std::string& path, WriterOptions options);
  /// Closes (like close()) unless already closed; errors are swallowed, call close() to see them.
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Returns the new schema's id (from 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Returns the new channel's id (from 0). schema_id 0 means no schema.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             const std::uint8_t* data, std::size_t size);
  /// Writes the open chunk (if any) to the file (each record goes to the OS as it is written).
  void flush_chunk();
  /// Drops the open chunk without writing it (after flush_chunk failed);
  /// returns how many of its messages each channel lost.
  std::map<std::uint16_t, std::uint64_t> discard_chunk();
  /// Writes the summary and footer and renames the file to its final name.
  void close();
  /// Closes the file as it stands, without a summary, under the temporary name.
  void abandon();

  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }
  std::uint64_t bytes_written() const { return offset_ + chunk_records_.size(); }
  /// Messages written, the open chunk's included.
  std::uint64_t message_count() const { return stats_.message_count + chunk_message_count_; }

 private:
  void emit(const std::vector<std::uint8_t>& bytes, bool in_data_section);
  void write_summary();
  void check_open(const char* what) const;

  std::string path_;
  std::string temp_path_;
  WriterOptions options_;
  int fd_ = -1;
  std::uint64_t offset_ = 0;    ///< bytes in the file so far
  std::uint32_t data_crc_ = 0;  ///< over every byte before DataEnd
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics stats_;
  std::vector<ChunkIndex> chunk_indexes_;
  // The open chunk.
  std::vector<std::uint8_t> chunk_records_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_message_index_;
  std::uint64_t chunk_start_ns_ = 0;
  std::uint64_t chunk_end_ns_ = 0;
  std::uint64_t chunk_message_count_ = 0;
};

}  // namespace wns::mcap

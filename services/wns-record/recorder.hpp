// The file side of wns-record: one MCAP channel per topic (schema omgidl
// with the IDL text under the fully scoped type name, messages cdr as they
// arrived), rotation to a new file by size or by duration.
#pragma once

#include "raw_topics.hpp"
#include "wns/mcap/writer.hpp"

#include <memory>
#include <string>
#include <vector>

namespace wns::record {

struct RecordOptions {
  std::string output;                  ///< path of the recording; with rotation NAME.mcap gives NAME_000.mcap, ...
  mcap::WriterOptions writer;
  std::uint64_t split_size_bytes = 0;  ///< 0: no rotation by size
  double split_duration_s = 0.0;       ///< 0: no rotation by duration (of log time)
};

/// The file name of part `index` of a rotated recording.
std::string part_path(const std::string& output, int index);

class RecordingFiles {
 public:
  RecordingFiles(RecordOptions options, std::vector<const raw::TopicInfo*> topics);
  /// topic_index into the topics given at construction.
  void write(std::size_t topic_index, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             const std::vector<std::uint8_t>& bytes);
  /// Writes the open chunk, so that a kill loses nothing before this point.
  void flush();
  /// Closes (and renames) the current file.
  void close();

  std::uint64_t messages() const { return messages_; }
  std::uint64_t bytes() const { return bytes_closed_ + (writer_ ? writer_->bytes_written() : 0); }
  const std::vector<std::string>& files() const { return files_; }

 private:
  void open_next();
  RecordOptions options_;
  std::vector<const raw::TopicInfo*> topics_;
  std::unique_ptr<mcap::Writer> writer_;
  std::vector<std::uint16_t> channel_ids_;
  std::vector<std::uint32_t> sequences_;
  std::vector<std::string> files_;
  bool rotating_ = false;
  int part_ = 0;
  std::uint64_t file_start_ns_ = 0;
  bool file_has_messages_ = false;
  std::uint64_t messages_ = 0;
  std::uint64_t bytes_closed_ = 0;
};

}  // namespace wns::record

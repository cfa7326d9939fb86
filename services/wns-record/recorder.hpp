// The file side of wns-record: one MCAP channel per topic (schema omgidl
// with the IDL text under the fully scoped type name, messages cdr as they
// arrived), rotation to a new file by size or by duration.
//
// A write that fails (a full disk) does not stop the recording: the chunk
// that could not be written is counted as dropped, the file is closed with
// its summary if there is room for it (else left as NAME.part, ending with
// its last complete chunk, for wns-info --recover), and writing is suspended:
// samples offered meanwhile are counted as dropped, per topic, until
// try_resume() opens the next part file, which it does only when the file
// system has room for the file's header and two chunks and, after a full
// disk, only once that much has come back since the failure (cutting the
// failed file back to its last complete chunk frees a little room that the
// next file would take, only to fail on its first chunk).
#pragma once

#include "wns/dds/raw_topics.hpp"
#include "wns/mcap/writer.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wns::record {

struct RecordOptions {
  std::string output;  ///< path of the recording; with rotation NAME.mcap gives NAME_000.mcap, ...
  mcap::WriterOptions writer;
  std::uint64_t split_size_bytes = 0;  ///< 0: no rotation by size
  double split_duration_s = 0.0;       ///< 0: no rotation by duration (of log time)
};

/// Whether writing may resume: room_now (bytes free now, nullopt when not known) holds need (the next file's
/// header and two chunks) and, when the write failed for want of space, exceeds room_at_failure (what was free
/// once the failed file was closed) by need as well.
bool room_to_resume(std::optional<std::uint64_t> room_now, std::optional<std::uint64_t> room_at_failure,
                    std::uint64_t need);

/// The file name of part `index` of a rotated recording.
std::string part_path(const std::string& output, int index);

class RecordingFiles {
 public:
  RecordingFiles(RecordOptions options, std::vector<const dds::TopicInfo*> topics);
  /// topic_index into the topics given at construction. While suspended the sample is counted as dropped.
  void write(std::size_t topic_index, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             const std::vector<std::uint8_t>& bytes);
  /// Writes the open chunk, so that a kill loses nothing before this point.
  void flush();
  /// Closes (and renames) the current file.
  void close();
  /// While suspended: opens the next part file; false (and still suspended) when the file system has no
  /// room for its header and two chunks, or the file cannot be started.
  bool try_resume();

  /// Writing stopped by a failed write; error() says which file and why.
  bool suspended() const { return suspended_; }
  const std::string& error() const { return error_; }
  /// What happened to the file being written when the write failed.
  const std::string& error_file_note() const { return error_file_note_; }
  /// The file being written, "" while suspended.
  std::string current_file() const { return writer_ ? writer_->path() : std::string(); }

  /// Samples in the files (the open chunk's included), per topic and in all.
  std::uint64_t messages() const { return messages_; }
  std::uint64_t messages(std::size_t topic_index) const { return written_[topic_index]; }
  /// Samples that could not be written, per topic and in all.
  std::uint64_t dropped() const { return dropped_total_; }
  std::uint64_t dropped(std::size_t topic_index) const { return dropped_[topic_index]; }
  std::uint64_t bytes() const { return bytes_closed_ + (writer_ ? writer_->bytes_written() : 0); }
  const std::vector<std::string>& files() const { return files_; }

 private:
  void open_next();
  void suspend(const mcap::McapError& e);
  /// After a failed write: what is free now if it failed for want of space, else nothing to wait for.
  void note_room_at_failure(const mcap::McapError& e);
  RecordOptions options_;
  std::vector<const dds::TopicInfo*> topics_;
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
  std::vector<std::uint64_t> written_;
  std::vector<std::uint64_t> dropped_;
  std::uint64_t dropped_total_ = 0;
  bool suspended_ = false;
  std::uint64_t header_bytes_ = 0;                ///< the first file's bytes before its first chunk
  std::optional<std::uint64_t> room_at_failure_;  ///< bytes free after a write failed for want of space
  std::string error_;
  std::string error_file_note_;
};

}  // namespace wns::record

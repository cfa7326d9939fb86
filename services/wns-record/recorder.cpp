#include "recorder.hpp"

#include "wns/idl/text.hpp"

#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace wns::record {

std::string part_path(const std::string& output, int index) {
  const std::size_t slash = output.find_last_of('/');
  const std::size_t dot = output.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  char number[16];
  std::snprintf(number, sizeof(number), "_%03d", index);
  return has_ext ? output.substr(0, dot) + number + output.substr(dot) : output + number + ".mcap";
}

RecordingFiles::RecordingFiles(RecordOptions options, std::vector<const dds::TopicInfo*> topics)
    : options_(std::move(options)),
      topics_(std::move(topics)),
      written_(topics_.size(), 0),
      dropped_(topics_.size(), 0) {
  rotating_ = options_.split_size_bytes > 0 || options_.split_duration_s > 0.0;
  open_next();
  header_bytes_ = writer_->bytes_written();
  // Without rotation the files after a failed write are NAME_001.mcap, ...
  if (!rotating_) part_ = 1;
}

namespace {

/// Bytes free to an unprivileged writer on the file system of path's directory; nullopt when not known.
std::optional<std::uint64_t> free_bytes(const std::string& path) {
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  struct statvfs s {};
  if (statvfs(dir.c_str(), &s) != 0) return std::nullopt;
  return static_cast<std::uint64_t>(s.f_bavail) * static_cast<std::uint64_t>(s.f_frsize);
}

bool out_of_space(int system_error) { return system_error == ENOSPC || system_error == EDQUOT; }

}  // namespace

bool room_to_resume(std::optional<std::uint64_t> room_now, std::optional<std::uint64_t> room_at_failure,
                    std::uint64_t need) {
  if (!room_now) return true;  // not known: trying is the only way to find out
  if (*room_now < need) return false;
  return !room_at_failure || *room_now >= *room_at_failure + need;
}

// Throws McapError, with no file left behind, when the new file cannot be started.
void RecordingFiles::open_next() {
  const std::string path = rotating_ || !files_.empty() || suspended_ ? part_path(options_.output, part_)
                                                                      : options_.output;
  writer_ = std::make_unique<mcap::Writer>(path, options_.writer);
  try {
    channel_ids_.clear();
    for (const dds::TopicInfo* t : topics_) {
      const std::uint16_t schema = writer_->add_schema(t->type_name, "omgidl", wns::idl::kWnsIdl);
      channel_ids_.push_back(writer_->add_channel(schema, t->topic, "cdr",
                                                  {{"dds_type", t->type_name},
                                                   {"qos_reader_profile", t->reader_profile},
                                                   {"qos_writer_profile", t->writer_profile}}));
    }
  } catch (const mcap::McapError&) {
    writer_->abandon();
    std::remove(writer_->temp_path().c_str());
    writer_.reset();
    throw;
  }
  if (rotating_) ++part_;
  sequences_.assign(topics_.size(), 0);
  file_has_messages_ = false;
}

void RecordingFiles::write(std::size_t topic_index, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                           const std::vector<std::uint8_t>& bytes) {
  if (suspended_) {
    ++dropped_[topic_index];
    ++dropped_total_;
    return;
  }
  try {
    if (rotating_ && file_has_messages_) {
      const bool too_big = options_.split_size_bytes > 0 && writer_->bytes_written() >= options_.split_size_bytes;
      const bool too_long = options_.split_duration_s > 0.0 && log_time_ns >= file_start_ns_ &&
                            static_cast<double>(log_time_ns - file_start_ns_) * 1e-9 >= options_.split_duration_s;
      if (too_big || too_long) {
        close();
        if (!suspended_) open_next();
      }
    }
  } catch (const mcap::McapError& e) {
    if (e.kind() != mcap::ErrorKind::kIo) throw;
    suspend(e);
  }
  if (suspended_) {
    ++dropped_[topic_index];
    ++dropped_total_;
    return;
  }
  if (!file_has_messages_) {
    file_start_ns_ = log_time_ns;
    file_has_messages_ = true;
  }
  ++messages_;
  ++written_[topic_index];
  try {
    writer_->write(channel_ids_[topic_index], sequences_[topic_index]++, log_time_ns, publish_time_ns, bytes.data(),
                   bytes.size());
  } catch (const mcap::McapError& e) {
    if (e.kind() != mcap::ErrorKind::kIo) throw;
    suspend(e);
  }
}

void RecordingFiles::flush() {
  if (!writer_) return;
  try {
    writer_->flush_chunk();
  } catch (const mcap::McapError& e) {
    if (e.kind() != mcap::ErrorKind::kIo) throw;
    suspend(e);
  }
}

void RecordingFiles::suspend(const mcap::McapError& e) {
  suspended_ = true;
  error_ = e.what();
  if (!writer_) {  // a new part file could not be started: nothing of it is left
    error_file_note_ = "no new file started";
    note_room_at_failure(e);
    return;
  }
  // The open chunk did not reach the file: its samples are dropped.
  for (const auto& [channel, n] : writer_->discard_chunk()) {
    const auto topic =
        static_cast<std::size_t>(std::find(channel_ids_.begin(), channel_ids_.end(), channel) - channel_ids_.begin());
    written_[topic] -= n;
    dropped_[topic] += n;
    messages_ -= n;
    dropped_total_ += n;
  }
  std::string close_problem;
  bool closed = false;
  if (writer_->is_open()) {
    try {
      writer_->close();
      closed = true;
    } catch (const mcap::McapError& close_error) {
      close_problem = std::string(" (") + close_error.what() + ")";
    }
  }
  const std::string samples = std::to_string(writer_->message_count()) + " samples";
  if (closed) {
    error_file_note_ = writer_->path() + " closed with its " + samples;
    files_.push_back(writer_->path());
  } else {
    error_file_note_ = writer_->temp_path() + " left without its summary" + close_problem +
                       ": wns-info --recover salvages its " + samples;
    files_.push_back(writer_->temp_path());
  }
  bytes_closed_ += writer_->bytes_written();
  writer_.reset();
  note_room_at_failure(e);
}

void RecordingFiles::note_room_at_failure(const mcap::McapError& e) {
  room_at_failure_ = out_of_space(e.system_error()) ? free_bytes(options_.output) : std::nullopt;
}

bool RecordingFiles::try_resume() {
  if (!suspended_) return true;
  // A file system that is still full would take the next file's header and fail on its first chunk: one
  // part file per retry.
  const std::uint64_t need = header_bytes_ + 2 * static_cast<std::uint64_t>(options_.writer.chunk_size_bytes);
  if (!room_to_resume(free_bytes(options_.output), room_at_failure_, need)) return false;
  try {
    open_next();
  } catch (const mcap::McapError& e) {
    if (e.kind() != mcap::ErrorKind::kIo) throw;
    error_ = e.what();
    if (out_of_space(e.system_error())) room_at_failure_ = free_bytes(options_.output);
    return false;
  }
  if (!rotating_) ++part_;
  suspended_ = false;
  return true;
}

void RecordingFiles::close() {
  if (!writer_) return;
  try {
    writer_->flush_chunk();
    writer_->close();
  } catch (const mcap::McapError& e) {
    if (e.kind() != mcap::ErrorKind::kIo) throw;
    suspend(e);
    return;
  }
  bytes_closed_ += writer_->bytes_written();
  files_.push_back(writer_->path());
  writer_.reset();
}

}  // namespace wns::record

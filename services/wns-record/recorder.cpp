#include "recorder.hpp"

#include "tool_args.hpp"

#include <cstdio>

namespace wns::record {

std::string part_path(const std::string& output, int index) {
  const std::size_t slash = output.find_last_of('/');
  const std::size_t dot = output.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  char number[16];
  std::snprintf(number, sizeof(number), "_%03d", index);
  return has_ext ? output.substr(0, dot) + number + output.substr(dot) : output + number + ".mcap";
}

RecordingFiles::RecordingFiles(RecordOptions options, std::vector<const raw::TopicInfo*> topics)
    : options_(std::move(options)), topics_(std::move(topics)) {
  rotating_ = options_.split_size_bytes > 0 || options_.split_duration_s > 0.0;
  open_next();
}

void RecordingFiles::open_next() {
  const std::string path = rotating_ ? part_path(options_.output, part_++) : options_.output;
  writer_ = std::make_unique<mcap::Writer>(path, options_.writer);
  channel_ids_.clear();
  sequences_.assign(topics_.size(), 0);
  for (const raw::TopicInfo* t : topics_) {
    const std::uint16_t schema = writer_->add_schema(t->type_name, "omgidl", raw::kWnsIdl);
    channel_ids_.push_back(writer_->add_channel(schema, t->topic, "cdr",
                                                {{"dds_type", t->type_name},
                                                 {"qos_reader_profile", t->reader_profile},
                                                 {"qos_writer_profile", t->writer_profile}}));
  }
  file_has_messages_ = false;
}

void RecordingFiles::write(std::size_t topic_index, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
                           const std::vector<std::uint8_t>& bytes) {
  if (rotating_ && file_has_messages_) {
    const bool too_big = options_.split_size_bytes > 0 && writer_->bytes_written() >= options_.split_size_bytes;
    const bool too_long = options_.split_duration_s > 0.0 && log_time_ns >= file_start_ns_ &&
                          static_cast<double>(log_time_ns - file_start_ns_) * 1e-9 >= options_.split_duration_s;
    if (too_big || too_long) {
      close();
      open_next();
    }
  }
  if (!file_has_messages_) {
    file_start_ns_ = log_time_ns;
    file_has_messages_ = true;
  }
  writer_->write(channel_ids_[topic_index], sequences_[topic_index]++, log_time_ns, publish_time_ns, bytes.data(),
                 bytes.size());
  ++messages_;
}

void RecordingFiles::flush() {
  if (writer_) writer_->flush_chunk();
}

void RecordingFiles::close() {
  if (!writer_) return;
  writer_->close();
  bytes_closed_ += writer_->bytes_written();
  files_.push_back(writer_->path());
  writer_.reset();
}

}  // namespace wns::record

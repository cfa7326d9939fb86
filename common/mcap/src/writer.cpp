#include "wns/mcap/writer.hpp"

#include "bytes.hpp"
#include "time_span.hpp"
#include "wns/mcap/crc32.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace wns::mcap {

using detail::ByteWriter;
using detail::widen_time_span;

namespace {

std::string io_error(const std::string& what, const std::string& path, int error = errno) {
  return what + " " + path + ": " + std::strerror(error);
}

void put_schema(ByteWriter& w, const Schema& s) {
  const std::size_t r = w.begin_record(Opcode::kSchema);
  w.u16(s.id);
  w.str(s.name);
  w.str(s.encoding);
  w.str(s.data);  // uint32 length-prefixed bytes, as a string
  w.end_record(r);
}

void put_channel(ByteWriter& w, const Channel& c) {
  const std::size_t r = w.begin_record(Opcode::kChannel);
  w.u16(c.id);
  w.u16(c.schema_id);
  w.str(c.topic);
  w.str(c.message_encoding);
  w.map(c.metadata);
  w.end_record(r);
}

void put_statistics(ByteWriter& s, const Statistics& st) {
  const std::size_t q = s.begin_record(Opcode::kStatistics);
  s.u64(st.message_count);
  s.u16(st.schema_count);
  s.u32(st.channel_count);
  s.u32(st.attachment_count);
  s.u32(st.metadata_count);
  s.u32(st.chunk_count);
  s.u64(st.message_start_time_ns);
  s.u64(st.message_end_time_ns);
  s.map(st.channel_message_counts);
  s.end_record(q);
}

void put_chunk_index(ByteWriter& s, const ChunkIndex& c) {
  const std::size_t q = s.begin_record(Opcode::kChunkIndex);
  s.u64(c.message_start_time_ns);
  s.u64(c.message_end_time_ns);
  s.u64(c.chunk_start_offset);
  s.u64(c.chunk_length);
  s.map(c.message_index_offsets);
  s.u64(c.message_index_length);
  s.str(c.compression);
  s.u64(c.compressed_size);
  s.u64(c.uncompressed_size);
  s.end_record(q);
}

}  // namespace

Writer::Writer(const std::string& path, WriterOptions options)
    : path_(path), temp_path_(path + options.temp_suffix), options_(std::move(options)) {
  if (options_.chunk_size_bytes == 0) options_.chunk_size_bytes = 1;
  fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int error = errno;
    throw McapError(ErrorKind::kIo, io_error("cannot create", temp_path_, error), error);
  }
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  w.raw(kMagic, kMagicSize);
  const std::size_t r = w.begin_record(Opcode::kHeader);
  w.str(options_.profile);
  w.str(options_.library);
  w.end_record(r);
  try {
    emit(out, true);
  } catch (const McapError&) {
    abandon();
    std::remove(temp_path_.c_str());  // it holds nothing
    throw;
  }
}

Writer::~Writer() {
  if (fd_ < 0) return;
  try {
    close();
  } catch (const McapError&) {
    // close() has left the temporary file with its complete records.
  }
}

void Writer::check_open(const char* what) const {
  if (fd_ < 0) throw McapError(ErrorKind::kIo, std::string(what) + " on the closed file " + path_);
}

// A record is written whole or not at all: after a short write (a full disk,
// a file size limit) the file is cut back to the end of the last complete
// record, so that it stays readable (and recoverable) up to there and the
// writer's offsets and CRC still describe it.
void Writer::emit(const std::vector<std::uint8_t>& bytes, bool in_data_section) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      std::string what = io_error("cannot write", temp_path_, error);
      if (done > 0 && (::ftruncate(fd_, static_cast<off_t>(offset_)) != 0 ||
                       ::lseek(fd_, static_cast<off_t>(offset_), SEEK_SET) < 0)) {
        what += " (and cannot cut it back to its last complete record: " + std::string(std::strerror(errno)) + ")";
      }
      throw McapError(ErrorKind::kIo, what, error);
    }
    done += static_cast<std::size_t>(n);
  }
  if (in_data_section) data_crc_ = crc32_update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

void Writer::abandon() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  check_open("add_schema");
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  put_schema(w, s);
  emit(out, true);
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  check_open("add_channel");
  if (schema_id > schemas_.size()) {
    throw McapError(ErrorKind::kBadRecord, "channel " + topic + ": unknown schema id " + std::to_string(schema_id));
  }
  Channel c{static_cast<std::uint16_t>(channels_.size()), schema_id, topic, message_encoding, metadata};
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  put_channel(w, c);
  emit(out, true);
  channels_.push_back(std::move(c));
  return channels_.back().id;
}

void Writer::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                   std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  check_open("write");
  if (channel_id >= channels_.size()) {
    throw McapError(ErrorKind::kBadRecord, "message on the unknown channel " + std::to_string(channel_id));
  }
  widen_time_span(chunk_records_.empty(), log_time_ns, log_time_ns, chunk_start_ns_, chunk_end_ns_);
  chunk_message_index_[channel_id].emplace_back(log_time_ns, chunk_records_.size());
  ByteWriter w(chunk_records_);
  const std::size_t r = w.begin_record(Opcode::kMessage);
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time_ns);
  w.u64(publish_time_ns);
  w.raw(data, size);
  w.end_record(r);
  ++chunk_message_count_;
  if (chunk_records_.size() >= options_.chunk_size_bytes) flush_chunk();
}

std::map<std::uint16_t, std::uint64_t> Writer::discard_chunk() {
  std::map<std::uint16_t, std::uint64_t> discarded;
  for (const auto& [channel_id, entries] : chunk_message_index_) discarded[channel_id] = entries.size();
  chunk_records_.clear();
  chunk_message_index_.clear();
  chunk_message_count_ = 0;
  return discarded;
}

void Writer::flush_chunk() {
  check_open("flush_chunk");
  if (!chunk_records_.empty()) {
    const std::vector<std::uint8_t> compressed =
        compress(options_.compression, chunk_records_.data(), chunk_records_.size(), options_.zstd_level);
    ChunkIndex index;
    index.message_start_time_ns = chunk_start_ns_;
    index.message_end_time_ns = chunk_end_ns_;
    index.chunk_start_offset = offset_;
    index.compression = compression_name(options_.compression);
    index.compressed_size = compressed.size();
    index.uncompressed_size = chunk_records_.size();
    std::vector<std::uint8_t> out;
    out.reserve(compressed.size() + 64);
    ByteWriter w(out);
    const std::size_t r = w.begin_record(Opcode::kChunk);
    w.u64(chunk_start_ns_);
    w.u64(chunk_end_ns_);
    w.u64(chunk_records_.size());
    w.u32(crc32_update(0, chunk_records_.data(), chunk_records_.size()));
    w.str(index.compression);
    w.u64(compressed.size());
    w.raw(compressed.data(), compressed.size());
    w.end_record(r);
    index.chunk_length = out.size();
    // One message index per channel, after the chunk (offsets into the uncompressed records).
    for (const auto& [channel_id, entries] : chunk_message_index_) {
      index.message_index_offsets[channel_id] = offset_ + out.size();
      const std::size_t m = w.begin_record(Opcode::kMessageIndex);
      w.u16(channel_id);
      const std::size_t a = w.begin_length32();
      for (const auto& [t, at] : entries) {
        w.u64(t);
        w.u64(at);
      }
      w.end_length32(a);
      w.end_record(m);
    }
    index.message_index_length = out.size() - index.chunk_length;
    emit(out, true);
    // The statistics count what is in the file, not what failed to reach it.
    widen_time_span(stats_.message_count == 0, chunk_start_ns_, chunk_end_ns_, stats_.message_start_time_ns,
                    stats_.message_end_time_ns);
    stats_.message_count += chunk_message_count_;
    for (const auto& [channel_id, entries] : chunk_message_index_) {
      stats_.channel_message_counts[channel_id] += entries.size();
    }
    chunk_indexes_.push_back(std::move(index));
    ++stats_.chunk_count;
    discard_chunk();
  }
}

void Writer::close() {
  check_open("close");
  // Without its summary the file is left under the temporary name, ending
  // with its last complete chunk, as a killed writer would leave it.
  try {
    flush_chunk();
  } catch (const McapError&) {
    abandon();
    throw;
  }
  const std::uint64_t data_end = offset_;
  try {
    write_summary();
  } catch (const McapError& e) {
    const bool cut = ::ftruncate(fd_, static_cast<off_t>(data_end)) == 0;
    abandon();
    if (cut) throw;
    throw McapError(e.kind(),
                    std::string(e.what()) + " (and cannot cut off its partial summary: " + std::strerror(errno) + ")",
                    e.system_error());
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int error = errno;
    throw McapError(ErrorKind::kIo, io_error("cannot close", temp_path_, error), error);
  }
  if (temp_path_ != path_ && std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    throw McapError(ErrorKind::kIo, io_error("cannot rename " + temp_path_ + " to", path_));
  }
}

void Writer::write_summary() {
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  std::size_t r = w.begin_record(Opcode::kDataEnd);
  w.u32(data_crc_);
  w.end_record(r);
  emit(out, false);

  // Summary: one group per record kind, then the offsets of the groups.
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> summary;
  ByteWriter s(summary);
  struct Group {
    Opcode op;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& body) {
    const std::size_t before = summary.size();
    body();
    if (summary.size() > before) groups.push_back({op, summary_start + before, summary.size() - before});
  };
  group(Opcode::kSchema, [&] {
    for (const Schema& x : schemas_) put_schema(s, x);
  });
  group(Opcode::kChannel, [&] {
    for (const Channel& x : channels_) put_channel(s, x);
  });
  group(Opcode::kStatistics, [&] {
    stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
    stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
    put_statistics(s, stats_);
  });
  group(Opcode::kChunkIndex, [&] {
    for (const ChunkIndex& c : chunk_indexes_) put_chunk_index(s, c);
  });
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    const std::size_t q = s.begin_record(Opcode::kSummaryOffset);
    s.u8(static_cast<std::uint8_t>(g.op));
    s.u64(g.start);
    s.u64(g.length);
    s.end_record(q);
  }
  // Footer; its CRC covers the summary up to and including the footer's offset fields.
  s.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  s.u64(kFooterRecordSize - kRecordPrefixSize);
  s.u64(summary_start);
  s.u64(summary_offset_start);
  s.u32(crc32_update(0, summary.data(), summary.size()));
  s.raw(kMagic, kMagicSize);
  emit(summary, false);
}

}  // namespace wns::mcap

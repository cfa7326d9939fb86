#include "wns/mcap/reader.hpp"

#include "bytes.hpp"
#include "time_span.hpp"
#include "wns/mcap/compression.hpp"
#include "wns/mcap/crc32.hpp"

#include <cstring>

namespace wns::mcap {

using detail::Cursor;
using detail::widen_time_span;

const char* opcode_name(std::uint8_t opcode) {
  static const char* const names[] = {"unknown",    "Header",        "Footer",          "Schema",
                                      "Channel",    "Message",       "Chunk",           "MessageIndex",
                                      "ChunkIndex", "Attachment",    "AttachmentIndex", "Statistics",
                                      "Metadata",   "MetadataIndex", "SummaryOffset",   "DataEnd"};
  return opcode < sizeof(names) / sizeof(names[0]) ? names[opcode] : "unknown";
}

const char* error_kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kIo: return "i/o";
    case ErrorKind::kTruncated: return "truncated";
    case ErrorKind::kBadMagic: return "wrong magic";
    case ErrorKind::kBadCrc: return "bad CRC";
    case ErrorKind::kBadLength: return "bad length";
    case ErrorKind::kBadRecord: return "bad record";
    default: return "unsupported";
  }
}

namespace {

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%08x", v);
  return buf;
}

std::string record_what(std::uint8_t op, std::uint64_t at) {
  return std::string(opcode_name(op)) + " record (opcode " + std::to_string(op) + ") at byte " + std::to_string(at);
}

}  // namespace

// The state of one scan.
struct Reader::Scan {
  Reader& r;
  const MessageCallback& on_message;
  ScanResult result;
  std::uint32_t data_crc = 0;
  bool in_data = true;  // before DataEnd
  bool saw_header = false;

  void fail(ErrorKind kind, const std::string& what) const { throw McapError(kind, r.name_ + ": " + what); }

  void add_schema(Cursor& c) {
    Schema s;
    s.id = c.u16("id");
    s.name = c.str("name");
    s.encoding = c.str("encoding");
    s.data = c.str("data");
    if (s.id == 0) fail(ErrorKind::kBadRecord, c.what() + ": schema id 0 is reserved");
    r.schemas_[s.id] = std::move(s);
  }

  void add_channel(Cursor& c) {
    Channel ch;
    ch.id = c.u16("id");
    ch.schema_id = c.u16("schema_id");
    ch.topic = c.str("topic");
    ch.message_encoding = c.str("message_encoding");
    c.map("metadata", ch.metadata);
    if (ch.schema_id != 0 && r.schemas_.count(ch.schema_id) == 0) {
      fail(ErrorKind::kBadRecord, c.what() + ": channel " + std::to_string(ch.id) + " (" + ch.topic +
                                      ") refers to the unknown schema " + std::to_string(ch.schema_id));
    }
    r.channels_[ch.id] = std::move(ch);
  }

  MessageView message(Cursor& c) {
    MessageView m;
    m.channel_id = c.u16("channel_id");
    m.sequence = c.u32("sequence");
    m.log_time_ns = c.u64("log_time");
    m.publish_time_ns = c.u64("publish_time");
    m.data = c.here();
    m.size = c.left();
    c.skip_rest();
    if (r.channels_.count(m.channel_id) == 0) {
      fail(ErrorKind::kBadRecord, c.what() + ": message on the unknown channel " + std::to_string(m.channel_id));
    }
    return m;
  }

  void deliver(const MessageView& m) {
    widen_time_span(result.messages == 0, m.log_time_ns, m.log_time_ns, result.message_start_time_ns,
                    result.message_end_time_ns);
    ++result.messages;
    ++result.channel_message_counts[m.channel_id];
    if (on_message) on_message(r.channels_.at(m.channel_id), m);
  }

  void chunk(Cursor& c, std::uint64_t at) {
    const std::uint64_t start_ns = c.u64("message_start_time");
    const std::uint64_t end_ns = c.u64("message_end_time");
    const std::uint64_t uncompressed_size = c.u64("uncompressed_size");
    const std::uint32_t uncompressed_crc = c.u32("uncompressed_crc");
    const std::string compression = c.str("compression");
    Cursor compressed = c.sub64("records");
    const std::string where = r.name_ + ": Chunk at byte " + std::to_string(at);
    const std::vector<std::uint8_t> records =
        decompress(compression, compressed.here(), compressed.left(), uncompressed_size, where);
    if (uncompressed_crc != 0) {
      const std::uint32_t crc = crc32_update(0, records.data(), records.size());
      if (crc != uncompressed_crc) {
        fail(ErrorKind::kBadCrc, "Chunk at byte " + std::to_string(at) + ": CRC of the uncompressed records is " +
                                     hex32(crc) + " but the chunk says " + hex32(uncompressed_crc));
      }
    }
    // Check every record of the chunk before delivering any of its messages.
    std::vector<MessageView> messages;
    std::size_t pos = 0;
    while (pos < records.size()) {
      const std::string inner = "record at byte " + std::to_string(pos) + " of the Chunk at byte " + std::to_string(at);
      if (records.size() - pos < kRecordPrefixSize) {
        fail(ErrorKind::kBadLength,
             inner + ": only " + std::to_string(records.size() - pos) + " bytes left, less than a record header");
      }
      Cursor h(records.data() + pos, kRecordPrefixSize, pos, inner);
      const std::uint8_t op = h.u8("opcode");
      const std::uint64_t len = h.u64("length");
      if (len > records.size() - pos - kRecordPrefixSize) {
        fail(ErrorKind::kBadLength, std::string(opcode_name(op)) + " " + inner + ": length " + std::to_string(len) +
                                        " runs past the end of the chunk (" +
                                        std::to_string(records.size() - pos - kRecordPrefixSize) + " bytes left)");
      }
      Cursor body(records.data() + pos + kRecordPrefixSize, static_cast<std::size_t>(len), pos + kRecordPrefixSize,
                  r.name_ + ": " + std::string(opcode_name(op)) + " " + inner);
      switch (static_cast<Opcode>(op)) {
        case Opcode::kSchema: add_schema(body); break;
        case Opcode::kChannel: add_channel(body); break;
        case Opcode::kMessage: messages.push_back(message(body)); break;
        default:
          fail(ErrorKind::kBadRecord, std::string(opcode_name(op)) + " " + inner + ": not allowed inside a chunk");
      }
      pos += kRecordPrefixSize + static_cast<std::size_t>(len);
    }
    for (const MessageView& m : messages) {
      if (m.log_time_ns < start_ns || m.log_time_ns > end_ns) {
        fail(ErrorKind::kBadRecord, "Chunk at byte " + std::to_string(at) + ": a message's log time " +
                                        std::to_string(m.log_time_ns) + " lies outside the chunk's [" +
                                        std::to_string(start_ns) + ", " + std::to_string(end_ns) + "]");
      }
    }
    ++result.chunks;
    result.compressions.insert(compression);
    for (const MessageView& m : messages) deliver(m);
  }

  void statistics(Cursor& c) {
    Statistics s;
    s.message_count = c.u64("message_count");
    s.schema_count = c.u16("schema_count");
    s.channel_count = c.u32("channel_count");
    s.attachment_count = c.u32("attachment_count");
    s.metadata_count = c.u32("metadata_count");
    s.chunk_count = c.u32("chunk_count");
    s.message_start_time_ns = c.u64("message_start_time");
    s.message_end_time_ns = c.u64("message_end_time");
    c.map("channel_message_counts", s.channel_message_counts);
    result.statistics = s;
    result.has_statistics = true;
  }

  void chunk_index(Cursor& c, std::uint64_t data_end) {
    ChunkIndex x;
    x.message_start_time_ns = c.u64("message_start_time");
    x.message_end_time_ns = c.u64("message_end_time");
    x.chunk_start_offset = c.u64("chunk_start_offset");
    x.chunk_length = c.u64("chunk_length");
    c.map("message_index_offsets", x.message_index_offsets);
    x.message_index_length = c.u64("message_index_length");
    x.compression = c.str("compression");
    x.compressed_size = c.u64("compressed_size");
    x.uncompressed_size = c.u64("uncompressed_size");
    if (x.chunk_start_offset > data_end || x.chunk_length > data_end - x.chunk_start_offset) {
      fail(ErrorKind::kBadLength, c.what() + ": the indexed chunk [" + std::to_string(x.chunk_start_offset) + ", +" +
                                      std::to_string(x.chunk_length) + ") runs past the data section");
    }
    result.chunk_indexes.push_back(std::move(x));
  }

  void message_index(Cursor& c) {
    c.u16("channel_id");
    Cursor entries = c.sub32("records");
    if (entries.left() % 16 != 0) {
      fail(ErrorKind::kBadLength,
           c.what() + ": message index entries of " + std::to_string(entries.left()) + " bytes, not a multiple of 16");
    }
  }

  /// One record of the file at `at`, content already read.
  /// Returns false at the footer.
  bool record(std::uint8_t op, std::uint64_t at, const std::vector<std::uint8_t>& content, std::uint64_t data_end) {
    Cursor c(content.data(), content.size(), at + kRecordPrefixSize, r.name_ + ": " + record_what(op, at));
    if (!saw_header && static_cast<Opcode>(op) != Opcode::kHeader) {
      fail(ErrorKind::kBadRecord, record_what(op, at) + ": the first record must be a Header");
    }
    switch (static_cast<Opcode>(op)) {
      case Opcode::kHeader:
        if (saw_header) fail(ErrorKind::kBadRecord, record_what(op, at) + ": a second Header");
        saw_header = true;
        r.profile_ = c.str("profile");
        r.library_ = c.str("library");
        break;
      case Opcode::kSchema: add_schema(c); break;
      case Opcode::kChannel: add_channel(c); break;
      case Opcode::kMessage:
        if (!in_data) fail(ErrorKind::kBadRecord, record_what(op, at) + ": a message after DataEnd");
        deliver(message(c));
        break;
      case Opcode::kChunk:
        if (!in_data) fail(ErrorKind::kBadRecord, record_what(op, at) + ": a chunk after DataEnd");
        chunk(c, at);
        break;
      case Opcode::kMessageIndex: message_index(c); break;
      case Opcode::kStatistics: statistics(c); break;
      case Opcode::kChunkIndex: chunk_index(c, data_end); break;
      case Opcode::kDataEnd: {
        const std::uint32_t crc = c.u32("data_section_crc");
        if (!in_data) fail(ErrorKind::kBadRecord, record_what(op, at) + ": a second DataEnd");
        if (crc != 0 && crc != data_crc) {
          fail(ErrorKind::kBadCrc, record_what(op, at) + ": CRC of the data section is " + hex32(data_crc) +
                                       " but DataEnd says " + hex32(crc));
        }
        in_data = false;
        break;
      }
      case Opcode::kFooter: return false;
      default: break;  // attachments, metadata, their indexes, summary offsets, unknown opcodes: skipped
    }
    return true;
  }

  /// The file's summary from its Footer, when the file ends with one and the magic (recover mode reads up to a
  /// Footer record instead). end becomes where the records end; summary_start stays 0 without a summary.
  void read_footer(std::uint64_t size, std::uint64_t& end, std::uint64_t& summary_start) {
    const std::uint64_t footer_at = size >= kMagicSize * 2 + kFooterRecordSize ? size - kMagicSize - kFooterRecordSize
                                                                               : 0;
    if (footer_at == 0) return;
    std::uint8_t tail[kFooterRecordSize + kMagicSize];
    r.source_->read(footer_at, sizeof(tail), tail);
    if (std::memcmp(tail + kFooterRecordSize, kMagic, kMagicSize) != 0) return;
    Cursor f(tail, kFooterRecordSize, footer_at, r.name_ + ": " + record_what(tail[0], footer_at));
    const std::uint8_t op = f.u8("opcode");
    const std::uint64_t len = f.u64("length");
    if (op != static_cast<std::uint8_t>(Opcode::kFooter) || len != kFooterRecordSize - kRecordPrefixSize) {
      fail(ErrorKind::kBadRecord, "the 29 bytes before the closing magic (byte " + std::to_string(footer_at) +
                                      ") are not a Footer record (opcode " + std::to_string(op) + ", length " +
                                      std::to_string(len) + ")");
    }
    summary_start = f.u64("summary_start");
    const std::uint64_t offsets_start = f.u64("summary_offset_start");
    const std::uint32_t crc = f.u32("summary_crc");
    if ((summary_start != 0 && (summary_start < kMagicSize || summary_start > footer_at)) ||
        (offsets_start != 0 && (offsets_start < summary_start || offsets_start > footer_at))) {
      fail(ErrorKind::kBadLength, "Footer at byte " + std::to_string(footer_at) + ": summary offsets " +
                                      std::to_string(summary_start) + " and " + std::to_string(offsets_start) +
                                      " lie outside the file's summary");
    }
    if (crc != 0 && summary_start != 0) {
      std::vector<std::uint8_t> summary(static_cast<std::size_t>(footer_at - summary_start));
      r.source_->read(summary_start, summary.size(), summary.data());
      std::uint32_t got = crc32_update(0, summary.data(), summary.size());
      got = crc32_update(got, tail, kFooterRecordSize - 4);
      if (got != crc) {
        fail(ErrorKind::kBadCrc, "Footer at byte " + std::to_string(footer_at) + ": CRC of the summary is " +
                                     hex32(got) + " but the footer says " + hex32(crc));
      }
    }
    end = footer_at;
    result.has_footer = true;
  }

  /// Every record from after the magic up to end, the data section's up to data_end; then the summary's
  /// statistics against what the data section held.
  void read_records(std::uint64_t end, std::uint64_t data_end) {
    std::uint64_t pos = kMagicSize;
    std::vector<std::uint8_t> content;
    while (pos < end) {
      std::uint8_t prefix[kRecordPrefixSize];
      if (end - pos < kRecordPrefixSize) {
        fail(ErrorKind::kTruncated, "record at byte " + std::to_string(pos) + ": the file ends after " +
                                        std::to_string(end - pos) + " of its 9 header bytes");
      }
      r.source_->read(pos, kRecordPrefixSize, prefix);
      Cursor h(prefix, kRecordPrefixSize, pos, r.name_);
      const std::uint8_t op = h.u8("opcode");
      const std::uint64_t len = h.u64("length");
      const std::uint64_t left = end - pos - kRecordPrefixSize;
      if (len > left) {
        fail(result.has_footer ? ErrorKind::kBadLength : ErrorKind::kTruncated,
             record_what(op, pos) + ": length " + std::to_string(len) + " runs past the end of the " +
                 (result.has_footer ? "records (" : "file (truncated: ") + std::to_string(left) + " bytes left)");
      }
      content.resize(static_cast<std::size_t>(len));
      r.source_->read(pos + kRecordPrefixSize, content.size(), content.data());
      if (!record(op, pos, content, data_end)) {
        result.has_footer = true;
        break;
      }
      if (in_data) {
        data_crc = crc32_update(data_crc, prefix, kRecordPrefixSize);
        data_crc = crc32_update(data_crc, content.data(), content.size());
      }
      pos += kRecordPrefixSize + len;
    }
    if (!saw_header) fail(ErrorKind::kTruncated, "no Header record after the magic");
    if (result.has_statistics) {
      const Statistics& st = result.statistics;
      if (st.message_count != result.messages || st.chunk_count != result.chunks) {
        fail(ErrorKind::kBadRecord, "the summary's statistics say " + std::to_string(st.message_count) +
                                        " messages in " + std::to_string(st.chunk_count) +
                                        " chunks, the data section holds " + std::to_string(result.messages) + " in " +
                                        std::to_string(result.chunks));
      }
    }
  }
};

Reader::Reader(std::unique_ptr<Source> source, std::string name) : source_(std::move(source)), name_(std::move(name)) {}

Reader Reader::open_file(const std::string& path) { return Reader(std::make_unique<FileSource>(path), path); }

ScanResult Reader::scan(const MessageCallback& on_message, const ScanOptions& options) {
  schemas_.clear();
  channels_.clear();
  Scan s{*this, on_message, {}, 0, true, false};
  const std::uint64_t size = source_->size();
  std::uint8_t magic[kMagicSize];
  if (size < kMagicSize) {
    s.fail(ErrorKind::kTruncated, "the file is " + std::to_string(size) + " bytes, shorter than the MCAP magic");
  }
  source_->read(0, kMagicSize, magic);
  if (std::memcmp(magic, kMagic, kMagicSize) != 0) {
    s.fail(ErrorKind::kBadMagic, "does not start with the MCAP magic (89 4D 43 41 50 30 0D 0A) at byte 0");
  }
  s.data_crc = crc32_update(0, magic, kMagicSize);

  // A closed file ends with the footer and the magic.
  std::uint64_t end = size;  // records end here
  std::uint64_t summary_start = 0;
  if (!options.recover) s.read_footer(size, end, summary_start);  // recover mode reads up to a Footer record
  if (!s.result.has_footer && !options.recover) {
    s.fail(ErrorKind::kTruncated, "does not end with a Footer and the MCAP magic: the file is truncated or its "
                                  "writer did not close it (wns-info --recover salvages its complete chunks)");
  }
  try {
    s.read_records(end, summary_start != 0 ? summary_start : end);
  } catch (const McapError& e) {
    if (!options.recover) throw;
    s.result.problem = e.what();
    s.result.problem_kind = e.kind();
  }
  return s.result;
}

}  // namespace wns::mcap

// Reads an MCAP file front to back, checking as it goes: the magic at both
// ends, every record's length against its container and the file, the
// chunk CRCs and sizes, the data section and summary CRCs, that messages
// name known channels and channels known schemas, and that the summary's
// statistics match the messages found. Any violation throws McapError with
// the file name, the byte offset and the record; nothing is read out of
// bounds. In recover mode the scan instead stops at the first damaged or
// incomplete record and reports it, having delivered every message of every
// complete chunk before it (what a killed writer leaves).
#pragma once

#include "wns/mcap/records.hpp"
#include "wns/mcap/source.hpp"

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace wns::mcap {

struct ScanOptions {
  bool recover = false;  ///< stop at the first damage and report it instead of throwing
};

struct ScanResult {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
  std::uint64_t message_start_time_ns = 0;  ///< of the messages found (0 when none)
  std::uint64_t message_end_time_ns = 0;
  std::set<std::string> compressions;  ///< of the chunks ("" for none)
  bool has_footer = false;             ///< a complete, closed file
  bool has_statistics = false;
  Statistics statistics;                  ///< from the summary, when has_statistics
  std::vector<ChunkIndex> chunk_indexes;  ///< from the summary
  /// Recover mode: the first damage met, or "" when the file is whole.
  std::string problem;
  ErrorKind problem_kind = ErrorKind::kIo;
  std::uint64_t messages_lost_hint = 0;  ///< records in the damaged chunk, when it decompressed
};

using MessageCallback = std::function<void(const Channel& channel, const MessageView& message)>;

class Reader {
 public:
  /// name is used in error messages (the path).
  Reader(std::unique_ptr<Source> source, std::string name);
  /// Reads a file; throws McapError kIo when it cannot be opened.
  static Reader open_file(const std::string& path);

  /// Scans the whole file, calling on_message (may be empty) for each message in file order.
  ScanResult scan(const MessageCallback& on_message, const ScanOptions& options = {});

  /// Known after a scan.
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }

 private:
  struct Scan;
  std::unique_ptr<Source> source_;
  std::string name_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::string profile_;
  std::string library_;
};

}  // namespace wns::mcap

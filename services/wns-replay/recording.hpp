// A recording (one file or a rotated set) loaded for replay: the messages of
// the chosen wns topics in log-time order, checked while reading.
#pragma once

#include "wns/dds/raw_topics.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wns::replay {

struct Entry {
  const dds::TopicInfo* topic = nullptr;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> bytes;
};

struct LoadOptions {
  std::string allow;  ///< topic names or patterns, comma-separated (empty: all)
  std::string deny;
  double start_s = 0.0;  ///< offsets from the first message of the recording
  double end_s = 0.0;    ///< 0: to the end
};

struct Recording {
  std::vector<Entry> entries;
  std::uint64_t first_log_time_ns = 0;  ///< of the whole recording
  std::uint64_t skipped = 0;            ///< messages on channels that are not wns topics or whose type differs
  std::vector<std::string> warnings;    ///< one per skipped channel
};

/// paths: comma-separated files. Throws mcap::McapError naming the file and byte.
Recording load_recording(const std::string& paths, const LoadOptions& options);

}  // namespace wns::replay

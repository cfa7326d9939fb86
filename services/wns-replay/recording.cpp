#include "recording.hpp"

#include "wns/mcap/reader.hpp"

#include <algorithm>
#include <map>

namespace wns::replay {

Recording load_recording(const std::string& paths, const LoadOptions& options) {
  Recording rec;
  std::vector<Entry> all;
  std::size_t begin = 0;
  while (begin <= paths.size()) {
    const std::size_t end = std::min(paths.find(',', begin), paths.size());
    const std::string path = paths.substr(begin, end - begin);
    begin = end + 1;
    if (path.empty()) continue;
    mcap::Reader reader = mcap::Reader::open_file(path);
    std::map<std::uint16_t, const dds::TopicInfo*> topic_of;  // nullptr: skipped
    reader.scan([&](const mcap::Channel& ch, const mcap::MessageView& m) {
      auto it = topic_of.find(ch.id);
      if (it == topic_of.end()) {
        const dds::TopicInfo* t = dds::find_topic(ch.topic);
        const auto schema = reader.schemas().find(ch.schema_id);
        if (t == nullptr) {
          rec.warnings.push_back(path + ": channel " + std::to_string(ch.id) + " (" + ch.topic +
                                 ") is not a wns topic: skipped");
        } else if (schema == reader.schemas().end() || schema->second.name != t->type_name ||
                   ch.message_encoding != "cdr") {
          rec.warnings.push_back(path + ": channel " + std::to_string(ch.id) + " (" + ch.topic +
                                 ") does not hold cdr " + t->type_name + ": skipped");
          t = nullptr;
        }
        it = topic_of.emplace(ch.id, t).first;
      }
      if (it->second == nullptr) {
        ++rec.skipped;
        return;
      }
      all.push_back({it->second, m.log_time_ns, m.publish_time_ns, std::vector<std::uint8_t>(m.data, m.data + m.size)});
    });
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Entry& a, const Entry& b) { return a.log_time_ns < b.log_time_ns; });
  if (all.empty()) return rec;
  rec.first_log_time_ns = all.front().log_time_ns;
  const auto from_ns = rec.first_log_time_ns + static_cast<std::uint64_t>(options.start_s * 1e9);
  const auto to_ns = options.end_s > 0.0 ? rec.first_log_time_ns + static_cast<std::uint64_t>(options.end_s * 1e9)
                                         : ~std::uint64_t{0};
  for (Entry& e : all) {
    if (e.log_time_ns < from_ns || e.log_time_ns > to_ns) continue;
    if (!options.allow.empty() && !dds::matches_any(e.topic->topic, options.allow)) continue;
    if (dds::matches_any(e.topic->topic, options.deny)) continue;
    rec.entries.push_back(std::move(e));
  }
  return rec;
}

}  // namespace wns::replay

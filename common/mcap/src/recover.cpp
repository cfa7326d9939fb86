#include "wns/mcap/recover.hpp"

#include "wns/mcap/reader.hpp"

#include <map>

namespace wns::mcap {

RecoverReport recover(const std::string& in_path, const std::string& out_path, const WriterOptions& options) {
  Reader reader = Reader::open_file(in_path);
  Writer writer(out_path, options);
  std::map<std::uint16_t, std::uint16_t> schema_ids;  // input -> output
  std::map<std::uint16_t, std::uint16_t> channel_ids;
  auto on_message = [&](const Channel& ch, const MessageView& m) {
    auto c = channel_ids.find(ch.id);
    if (c == channel_ids.end()) {
      std::uint16_t schema_id = 0;
      if (ch.schema_id != 0) {
        auto s = schema_ids.find(ch.schema_id);
        if (s == schema_ids.end()) {
          const Schema& in = reader.schemas().at(ch.schema_id);
          s = schema_ids.emplace(ch.schema_id, writer.add_schema(in.name, in.encoding, in.data)).first;
        }
        schema_id = s->second;
      }
      c = channel_ids.emplace(ch.id, writer.add_channel(schema_id, ch.topic, ch.message_encoding, ch.metadata)).first;
    }
    writer.write(c->second, m.sequence, m.log_time_ns, m.publish_time_ns, m.data, m.size);
  };
  ScanOptions scan_options;
  scan_options.recover = true;
  const ScanResult scanned = reader.scan(on_message, scan_options);
  writer.close();
  RecoverReport report;
  report.messages = scanned.messages;
  report.chunks = scanned.chunks;
  report.problem = scanned.problem;
  report.was_complete = scanned.problem.empty() && scanned.has_footer;
  return report;
}

}  // namespace wns::mcap

#include "summary.hpp"

#include <cstdio>
#include <ctime>

namespace wns::info {

namespace {

std::string utc(std::uint64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1000000000ULL);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%04d-%02d-%02dT%02d:%02d:%02d.%03uZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<unsigned>(ns % 1000000000ULL / 1000000ULL));
  return buf;
}

}  // namespace

void print_summary(std::ostream& out, const std::string& path, std::uint64_t file_bytes, const mcap::Reader& reader,
                   const mcap::ScanResult& scan) {
  const double duration_s =
      scan.messages > 0 ? static_cast<double>(scan.message_end_time_ns - scan.message_start_time_ns) * 1e-9 : 0.0;
  std::string compression;
  for (const std::string& c : scan.compressions)
    compression += (compression.empty() ? "" : ", ") + (c.empty() ? "none" : c);
  char line[512];
  out << "file:        " << path << " (" << file_bytes << " bytes)\n";
  out << "profile:     " << (reader.profile().empty() ? "(none)" : reader.profile()) << ", written by "
      << reader.library() << "\n";
  out << "messages:    " << scan.messages << " in " << scan.chunks << " chunks ("
      << (compression.empty() ? "none" : compression) << ")\n";
  if (scan.messages > 0) {
    std::snprintf(line, sizeof(line), "duration:    %.3f s, from %s to %s\n", duration_s,
                  utc(scan.message_start_time_ns).c_str(), utc(scan.message_end_time_ns).c_str());
    out << line;
  }
  out << "channels:    " << reader.channels().size() << "\n";
  for (const auto& [id, ch] : reader.channels()) {
    const auto it = scan.channel_message_counts.find(id);
    const std::uint64_t n = it == scan.channel_message_counts.end() ? 0 : it->second;
    std::string type = "(no schema)";
    std::string encoding;
    if (const auto s = reader.schemas().find(ch.schema_id); s != reader.schemas().end()) {
      type = s->second.name;
      encoding = s->second.encoding;
    }
    std::snprintf(line, sizeof(line), "  %-20s %-22s %10llu msgs  %9.2f Hz  %s/%s\n", ch.topic.c_str(), type.c_str(),
                  static_cast<unsigned long long>(n), duration_s > 0.0 ? static_cast<double>(n) / duration_s : 0.0,
                  encoding.c_str(), ch.message_encoding.c_str());
    out << line;
  }
}

void print_message(std::ostream& out, const mcap::Channel& channel, const mcap::MessageView& message) {
  static const char* const digits = "0123456789abcdef";
  std::string hex(message.size * 2, '0');
  for (std::size_t i = 0; i < message.size; ++i) {
    hex[2 * i] = digits[message.data[i] >> 4];
    hex[2 * i + 1] = digits[message.data[i] & 0x0F];
  }
  out << message.log_time_ns << ' ' << message.publish_time_ns << ' ' << channel.topic << ' ' << message.sequence << ' '
      << message.size << ' ' << hex << '\n';
}

}  // namespace wns::info

// libFuzzer target: any bytes through the MCAP reader, strict and in
// recover mode; only McapError may come out, and nothing may read out of
// bounds (AddressSanitizer). Checked: the scan's counts match the messages
// delivered, every message names a channel the reader knows, the time range
// covers the messages, and a strict scan that succeeds is also whole in
// recover mode with the same messages.
#include "fuzz_check.hpp"
#include "wns/mcap/reader.hpp"

#include <map>
#include <memory>
#include <optional>

namespace {

struct Outcome {
  std::optional<wns::mcap::ScanResult> result;  ///< empty when McapError was thrown
  std::uint64_t delivered = 0;
};

Outcome scan(const std::uint8_t* data, std::size_t size, bool recover) {
  wns::mcap::Reader reader(std::make_unique<wns::mcap::MemorySource>(data, size), "fuzz");
  wns::mcap::ScanOptions options;
  options.recover = recover;
  Outcome out;
  std::map<std::uint16_t, std::uint64_t> per_channel;
  std::uint64_t min_time = ~std::uint64_t{0};
  std::uint64_t max_time = 0;
  try {
    out.result = reader.scan(
        [&](const wns::mcap::Channel& channel, const wns::mcap::MessageView& m) {
          WNS_FUZZ_CHECK(channel.id == m.channel_id);
          WNS_FUZZ_CHECK(m.size == 0 || m.data != nullptr);
          ++per_channel[m.channel_id];
          ++out.delivered;
          if (m.log_time_ns < min_time) min_time = m.log_time_ns;
          if (m.log_time_ns > max_time) max_time = m.log_time_ns;
        },
        options);
  } catch (const wns::mcap::McapError&) {
    return out;
  }
  const wns::mcap::ScanResult& r = *out.result;
  WNS_FUZZ_CHECK(r.messages == out.delivered);
  WNS_FUZZ_CHECK(r.channel_message_counts == per_channel);
  for (const auto& [id, count] : per_channel) WNS_FUZZ_CHECK(reader.channels().count(id) == 1);
  if (r.messages > 0) WNS_FUZZ_CHECK(r.message_start_time_ns == min_time && r.message_end_time_ns == max_time);
  if (!recover) WNS_FUZZ_CHECK(r.problem.empty());
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Outcome strict = scan(data, size, false);
  const Outcome recovered = scan(data, size, true);
  if (strict.result) {
    WNS_FUZZ_CHECK(recovered.result && recovered.result->problem.empty());
    WNS_FUZZ_CHECK(recovered.delivered == strict.delivered);
  }
  return 0;
}

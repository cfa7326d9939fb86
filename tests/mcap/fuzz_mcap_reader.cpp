// libFuzzer target: any bytes through the MCAP reader, strict and in
// recover mode; only McapError may come out, and nothing may read out of
// bounds (AddressSanitizer).
#include "wns/mcap/reader.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (bool recover : {false, true}) {
    wns::mcap::Reader reader(std::make_unique<wns::mcap::MemorySource>(data, size), "fuzz");
    wns::mcap::ScanOptions options;
    options.recover = recover;
    std::size_t bytes = 0;
    try {
      reader.scan([&bytes](const wns::mcap::Channel&, const wns::mcap::MessageView& m) { bytes += m.size; }, options);
    } catch (const wns::mcap::McapError&) {
    }
  }
  return 0;
}

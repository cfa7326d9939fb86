// libFuzzer target: any bytes through the wearable IMU frame decoder
// (varint-delimited ImuBatch), once in one piece and once in chunks whose
// size the first input byte chooses. Checked: nothing throws; every frame
// delivered passes the wire contract's checks (device id, finite values,
// strictly increasing times); the counters match what was delivered and the
// bytes given; and the chunking changes neither the frames nor the number of
// rejections and skipped bytes.
#include "fuzz_check.hpp"
#include "wns/io/frame_decoder.hpp"

#include <algorithm>
#include <vector>

namespace {

struct Run {
  std::vector<wns::io::ImuFrame> frames;
  std::vector<wns::io::StreamError> errors;
  wns::io::SourceCounters counters;
};

void check_frame(const wns::io::ImuFrame& f) {
  WNS_FUZZ_CHECK(wns::io::is_valid_device_id(f.device_id));
  WNS_FUZZ_CHECK(!f.samples.empty());
  for (std::size_t k = 0; k < f.samples.size(); ++k) {
    const wns::pdr::ImuSample& s = f.samples[k];
    WNS_FUZZ_CHECK(std::isfinite(s.t_s) && s.accel_mps2.allFinite() && s.gyro_radps.allFinite());
    if (k > 0) WNS_FUZZ_CHECK(s.t_s > f.samples[k - 1].t_s);
  }
}

Run decode(const std::uint8_t* data, std::size_t size, std::size_t chunk) {
  Run run;
  wns::io::Handlers handlers;
  handlers.on_frame = [&run](const wns::io::ImuFrame& f) { run.frames.push_back(f); };
  handlers.on_error = [&run](const wns::io::StreamError& e) { run.errors.push_back(e); };
  wns::io::Outlet outlet(handlers);
  wns::io::FrameDecoder decoder("fuzz", 4096, outlet);
  for (std::size_t at = 0; at < size; at += chunk) {
    const std::size_t n = std::min(chunk, size - at);
    outlet.bytes_received(n);
    decoder.feed(data + at, n);
    WNS_FUZZ_CHECK(decoder.buffered_bytes() <= at + n);
  }
  decoder.finish();
  WNS_FUZZ_CHECK(decoder.buffered_bytes() == 0);
  run.counters = outlet.counters();
  return run;
}

bool same_frame(const wns::io::ImuFrame& a, const wns::io::ImuFrame& b) {
  if (a.device_id != b.device_id || a.sequence != b.sequence || a.time_base != b.time_base ||
      a.samples.size() != b.samples.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    if (a.samples[k].t_s != b.samples[k].t_s || a.samples[k].accel_mps2 != b.samples[k].accel_mps2 ||
        a.samples[k].has_gyro != b.samples[k].has_gyro || a.samples[k].gyro_radps != b.samples[k].gyro_radps) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 17;
  ++data;
  --size;

  const Run whole = decode(data, size, size == 0 ? 1 : size);
  const Run pieces = decode(data, size, chunk);
  for (const Run* run : {&whole, &pieces}) {
    std::uint64_t samples = 0;
    for (const wns::io::ImuFrame& f : run->frames) {
      check_frame(f);
      samples += f.samples.size();
    }
    WNS_FUZZ_CHECK(run->counters.frames == run->frames.size());
    WNS_FUZZ_CHECK(run->counters.samples == samples);
    WNS_FUZZ_CHECK(run->counters.bytes == size);
    WNS_FUZZ_CHECK(run->counters.bytes_discarded <= size);
    WNS_FUZZ_CHECK(run->counters.rejected() == run->errors.size());
    WNS_FUZZ_CHECK(run->counters.count(wns::io::ErrorKind::kTransport) == 0);
  }
  WNS_FUZZ_CHECK(whole.frames.size() == pieces.frames.size());
  for (std::size_t k = 0; k < whole.frames.size(); ++k) WNS_FUZZ_CHECK(same_frame(whole.frames[k], pieces.frames[k]));
  // The number of rejections and the bytes skipped do not depend on the
  // chunking; their kind may: a claimed length whose payload is all there
  // and does not parse is a parse failure, the same claim still incomplete
  // when a valid frame shows up inside it is a malformed length.
  WNS_FUZZ_CHECK(whole.counters.rejected() == pieces.counters.rejected());
  WNS_FUZZ_CHECK(whole.counters.bytes_discarded == pieces.counters.bytes_discarded);
  const auto other_kinds = [](const wns::io::SourceCounters& c) {
    return c.rejected() - c.count(wns::io::ErrorKind::kMalformedLength) - c.count(wns::io::ErrorKind::kParseFailure);
  };
  WNS_FUZZ_CHECK(other_kinds(whole.counters) == other_kinds(pieces.counters));
  return 0;
}

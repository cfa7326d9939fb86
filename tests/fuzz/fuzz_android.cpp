// libFuzzer target: any text through the Android GnssLogger reader. Nothing
// may throw; every error names a line of the input; every epoch's time is
// normalised and its pseudoranges, Doppler and C/N0 are finite.
#include "fuzz_check.hpp"
#include "wns/gnss/android_raw.hpp"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(wns::fuzz::as_text(data, size));
  const wns::gnss::AndroidLog log = wns::gnss::parse_android_log(in, "fuzz.txt");
  const long lines = wns::fuzz::line_count(data, size);
  for (const wns::gnss::ObsEpoch& e : log.obs.epochs) {
    WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.time));
    for (const wns::gnss::ObsSatellite& s : e.satellites) {
      for (const wns::gnss::ObsValue& v : s.values) WNS_FUZZ_CHECK(std::isfinite(v.value));
    }
  }
  for (const wns::gnss::ParseError& e : log.errors) {
    WNS_FUZZ_CHECK(e.line >= 0 && e.line <= lines + 1);
    WNS_FUZZ_CHECK(!e.message.empty());
  }
  WNS_FUZZ_CHECK(log.counters.epochs == static_cast<long>(log.obs.epochs.size()));
  return 0;
}

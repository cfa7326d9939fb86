// libFuzzer target: any text through the RINEX observation reader. Nothing
// may throw; every epoch, event and error names a line of the input, in
// order; times are normalised; values are finite.
#include "fuzz_check.hpp"
#include "wns/gnss/rinex_obs.hpp"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(wns::fuzz::as_text(data, size));
  const wns::gnss::ObsFile f = wns::gnss::parse_rinex_obs(in, "fuzz.obs");
  const long lines = wns::fuzz::line_count(data, size);

  long last_line = 0;
  for (const wns::gnss::ObsEpoch& e : f.epochs) {
    WNS_FUZZ_CHECK(e.line >= 1 && e.line <= lines);
    WNS_FUZZ_CHECK(e.line > last_line);
    last_line = e.line;
    WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.time));
    WNS_FUZZ_CHECK(std::isfinite(e.receiver_clock_s));
    for (const wns::gnss::ObsSatellite& s : e.satellites) {
      for (const wns::gnss::ObsValue& v : s.values) {
        WNS_FUZZ_CHECK(std::isfinite(v.value));
        WNS_FUZZ_CHECK(s.find(v.code) != nullptr);
      }
      (void)wns::gnss::select_observation(s, {"C1C", "C1", "P1"});
    }
  }
  for (const wns::gnss::ObsEvent& e : f.events) {
    WNS_FUZZ_CHECK(e.line >= 1 && e.line <= lines);
    if (e.has_time) WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.time));
  }
  for (const wns::gnss::ParseError& e : f.errors) {
    WNS_FUZZ_CHECK(e.line >= 0 && e.line <= lines + 1);
    WNS_FUZZ_CHECK(!e.message.empty());
  }
  if (f.header.has_approx_position) WNS_FUZZ_CHECK(f.header.approx_position_ecef_m.allFinite());
  WNS_FUZZ_CHECK(std::isfinite(f.header.version) && std::isfinite(f.header.interval_s));
  return 0;
}

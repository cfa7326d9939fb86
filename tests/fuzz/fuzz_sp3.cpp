// libFuzzer target: any text through the SP3 reader. Nothing may throw;
// errors name a line of the input; records have finite positions and
// clocks and normalised times.
#include "fuzz_check.hpp"
#include "wns/gnss/sp3.hpp"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(wns::fuzz::as_text(data, size));
  const wns::gnss::Sp3File f = wns::gnss::parse_sp3(in, "fuzz.sp3");
  const long lines = wns::fuzz::line_count(data, size);

  for (const wns::gnss::Sp3Record& r : f.records) {
    WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(r.time));
    WNS_FUZZ_CHECK(r.r_ecef_m.allFinite());
    if (r.has_clock) WNS_FUZZ_CHECK(std::isfinite(r.clock_s));
  }
  for (const wns::gnss::ParseError& e : f.errors) {
    WNS_FUZZ_CHECK(e.line >= 0 && e.line <= lines + 1);
    WNS_FUZZ_CHECK(!e.message.empty());
  }
  return 0;
}

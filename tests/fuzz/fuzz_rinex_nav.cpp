// libFuzzer target: any text through the RINEX navigation reader. Nothing
// may throw; every ephemeris and error names a line of the input; decoded
// values are finite and the times normalised.
#include "fuzz_check.hpp"
#include "wns/gnss/rinex_nav.hpp"

#include <sstream>

namespace {

bool all_finite(const wns::gnss::Ephemeris& e) {
  const double values[] = {e.toe_sow_s,
                           e.af0_s,
                           e.af1_sps,
                           e.af2_sps2,
                           e.iode,
                           e.crs_m,
                           e.delta_n_radps,
                           e.m0_rad,
                           e.cuc_rad,
                           e.e,
                           e.cus_rad,
                           e.sqrt_a_sqrtm,
                           e.cic_rad,
                           e.omega0_rad,
                           e.cis_rad,
                           e.i0_rad,
                           e.crc_m,
                           e.omega_rad,
                           e.omega_dot_radps,
                           e.idot_radps,
                           e.accuracy_m,
                           e.tgd_s,
                           e.tgd2_s,
                           e.iodc,
                           e.transmission_sow_s,
                           e.fit_interval_h};
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(wns::fuzz::as_text(data, size));
  const wns::gnss::NavFile f = wns::gnss::parse_rinex_nav(in, "fuzz.nav");
  const long lines = wns::fuzz::line_count(data, size);

  long last_line = 0;
  for (const wns::gnss::Ephemeris& e : f.ephemerides) {
    WNS_FUZZ_CHECK(e.line >= 1 && e.line <= lines);
    WNS_FUZZ_CHECK(e.line > last_line);
    last_line = e.line;
    WNS_FUZZ_CHECK(all_finite(e));
    WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.toc));
    WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.toe));
  }
  for (const wns::gnss::ParseError& e : f.errors) {
    WNS_FUZZ_CHECK(e.line >= 0 && e.line <= lines + 1);
    WNS_FUZZ_CHECK(!e.message.empty());
  }
  WNS_FUZZ_CHECK(f.skipped_records >= 0);
  WNS_FUZZ_CHECK(std::isfinite(f.version));
  for (double v : f.klobuchar_gps.alpha) WNS_FUZZ_CHECK(std::isfinite(v));
  for (double v : f.klobuchar_gps.beta) WNS_FUZZ_CHECK(std::isfinite(v));
  return 0;
}

// libFuzzer target: any text through the RINEX observation reader. Nothing
// may throw; every epoch, event and error names a line of the input, in
// order; times are normalised; values are finite; LLI and SSI are RINEX
// flags; every rejection counted is an error with its line; the multi-frequency
// path (every header code through the signal table, every epoch through
// build_candidates with every system and band) keeps to its table.
#include "fuzz_check.hpp"
#include "wns/gnss/measurements.hpp"
#include "wns/gnss/rinex_obs.hpp"
#include "wns/gnss/signals.hpp"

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
        WNS_FUZZ_CHECK(v.lli >= 0 && v.lli <= 7 && v.ssi >= 0 && v.ssi <= 9);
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
  const wns::gnss::ObsDecodeCounters& c = f.counters;
  WNS_FUZZ_CHECK(c.unknown_codes >= 0 && c.bad_lli >= 0 && c.bad_ssi >= 0);
  WNS_FUZZ_CHECK(static_cast<std::size_t>(c.unknown_codes + c.bad_lli + c.bad_ssi) <= f.errors.size());
  for (const auto& [system, codes] : f.header.obs_types) {
    for (const std::string& code : codes) {
      const wns::gnss::ObsCode oc = wns::gnss::parse_obs_code(system, code);
      if (oc.kind == wns::gnss::ObsCode::Kind::kSignal) WNS_FUZZ_CHECK(wns::gnss::band_info(oc.band).system == system);
    }
  }
  // Without ephemerides every satellite of a used system is counted as such, none becomes a candidate.
  const wns::gnss::MeasurementOptions every = wns::gnss::every_signal();
  for (const wns::gnss::ObsEpoch& e : f.epochs) {
    const wns::gnss::CandidateSet cs = wns::gnss::build_candidates(e, {}, every);
    WNS_FUZZ_CHECK(cs.satellites.empty());
    WNS_FUZZ_CHECK(cs.no_ephemeris >= 0 && cs.no_code >= 0 && cs.skipped_system >= 0 && cs.rejected_codes >= 0);
    WNS_FUZZ_CHECK(cs.warnings.size() == static_cast<std::size_t>(cs.rejected_codes));
  }
  if (f.header.has_approx_position) WNS_FUZZ_CHECK(f.header.approx_position_ecef_m.allFinite());
  WNS_FUZZ_CHECK(std::isfinite(f.header.version) && std::isfinite(f.header.interval_s));
  return 0;
}

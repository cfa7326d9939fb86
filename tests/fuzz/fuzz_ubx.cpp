// libFuzzer target: any bytes through the UBX framer (split_ubx) and the
// log decoder (RXM-RAWX, RXM-SFRBX with every navigation message decoder,
// NAV-PVT), then into
// the RINEX-side structures. Checked: every frame is the input's bytes at
// its offset with a good checksum, frames do not overlap, every byte is
// accounted for at most once, error offsets lie in the input, the decoder's
// counters add up to the frames it was given, and decoded times are normalised;
// the multi-signal RAWX conversion keeps only the signals of the table, each
// under its own system, and counts every other one; the carrier phase
// tracker over the epochs gives each difference a candidate of its epoch.
#include "fuzz_check.hpp"
#include "wns/gnss/carrier_phase.hpp"
#include "wns/gnss/signals.hpp"
#include "wns/gnss/ubx.hpp"
#include "wns/gnss/ubx_nav.hpp"

#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  const wns::gnss::UbxStream stream = wns::gnss::split_ubx(bytes, "fuzz.ubx");
  const long n = static_cast<long>(size);

  long frame_bytes = 0;
  long next_free = 0;
  int rawx_frames = 0;
  int pvt_frames = 0;
  int sfrbx_frames = 0;
  for (const wns::gnss::UbxFrame& f : stream.frames) {
    const long len = static_cast<long>(f.payload.size());
    WNS_FUZZ_CHECK(f.offset >= next_free);
    WNS_FUZZ_CHECK(f.offset + 8 + len <= n);
    const std::uint8_t* at = data + f.offset;
    WNS_FUZZ_CHECK(at[0] == 0xB5 && at[1] == 0x62 && at[2] == f.msg_class && at[3] == f.msg_id);
    WNS_FUZZ_CHECK((at[4] | (at[5] << 8)) == len);
    WNS_FUZZ_CHECK(len == 0 || std::memcmp(at + 6, f.payload.data(), f.payload.size()) == 0);
    std::uint8_t ck_a = 0;
    std::uint8_t ck_b = 0;
    wns::gnss::ubx_checksum(at + 2, static_cast<std::size_t>(4 + len), ck_a, ck_b);
    WNS_FUZZ_CHECK(ck_a == at[6 + len] && ck_b == at[7 + len]);
    next_free = f.offset + 8 + len;
    frame_bytes += 8 + len;
    rawx_frames += f.msg_class == 0x02 && f.msg_id == 0x15;
    pvt_frames += f.msg_class == 0x01 && f.msg_id == 0x07;
    sfrbx_frames += f.msg_class == 0x02 && f.msg_id == 0x13;
  }
  WNS_FUZZ_CHECK(stream.bytes_outside_frames >= 0 && stream.bytes_outside_frames + frame_bytes <= n);
  for (const wns::gnss::ParseError& e : stream.errors) WNS_FUZZ_CHECK(e.line >= 0 && e.line < n);

  const wns::gnss::UbxLog log = wns::gnss::decode_ubx_log(stream, "fuzz.ubx");
  const wns::gnss::NavDecodeCounters& c = log.counters;
  WNS_FUZZ_CHECK(c.rejected_frames >= 0 && c.gps_lnav_subframes >= 0 && c.gps_parity_failures >= 0 &&
                 c.other_messages >= 0 && c.gps_iode_mismatches >= 0);
  WNS_FUZZ_CHECK(static_cast<long>(log.rawx.size()) + static_cast<long>(log.pvt.size()) + c.rejected_frames +
                     c.sfrbx_messages() ==
                 rawx_frames + pvt_frames + sfrbx_frames);
  WNS_FUZZ_CHECK(static_cast<int>(log.rawx.size()) <= rawx_frames && static_cast<int>(log.pvt.size()) <= pvt_frames);
  WNS_FUZZ_CHECK(static_cast<int>(log.ephemerides.size()) <= c.gps_lnav_subframes + c.gps_cnav_messages +
                                                                 c.gal_inav_words + c.gal_fnav_pages + c.bds_subframes +
                                                                 c.bds_cnav1_subframes);
  WNS_FUZZ_CHECK(c.gps_iode_mismatches <= c.gps_lnav_subframes);
  WNS_FUZZ_CHECK(log.bytes_outside_frames == stream.bytes_outside_frames);
  WNS_FUZZ_CHECK(log.errors.size() >= stream.errors.size());
  for (const wns::gnss::ParseError& e : log.errors) WNS_FUZZ_CHECK(e.line >= 0 && e.line < n);

  for (const wns::gnss::RawxEpoch& e : log.rawx) WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.time));
  for (const wns::gnss::Ephemeris& e : log.ephemerides) {
    WNS_FUZZ_CHECK((e.system == 'G' || e.system == 'E' || e.system == 'C') && e.prn >= 0 && e.prn <= 255);
    WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.toe) && wns::fuzz::is_normal_gps_time(e.toc));
    WNS_FUZZ_CHECK(std::isfinite(e.sqrt_a_sqrtm) && std::isfinite(e.e) && std::isfinite(e.af0_s));
  }

  const wns::gnss::ObsFile obs = wns::gnss::obs_file_from_ubx(log);
  WNS_FUZZ_CHECK(obs.epochs.size() == log.rawx.size());
  long unknown = 0;
  for (std::size_t k = 0; k < obs.epochs.size(); ++k) {
    std::size_t known = 0;
    for (const wns::gnss::RawxMeasurement& m : log.rawx[k].measurements)
      known += wns::gnss::rawx_signal_code(m.system, m.signal_id).empty() ? 0 : 1;
    unknown += static_cast<long>(log.rawx[k].measurements.size() - known);
    std::size_t values = 0;
    for (const wns::gnss::ObsSatellite& s : obs.epochs[k].satellites) {
      values += s.values.size();
      for (const wns::gnss::ObsValue& v : s.values) {
        WNS_FUZZ_CHECK(wns::gnss::parse_obs_code(s.system, v.code).kind == wns::gnss::ObsCode::Kind::kSignal);
        WNS_FUZZ_CHECK(v.code[0] != 'L' || (v.lli >= 0 && v.lli <= 3));
      }
    }
    WNS_FUZZ_CHECK(values <= 4 * known);  // code, Doppler, C/N0 and carrier phase
  }
  WNS_FUZZ_CHECK(unknown == c.rawx_unknown_signals);
  const wns::gnss::NavFile nav = wns::gnss::nav_file_from_ubx(log);
  WNS_FUZZ_CHECK(nav.ephemerides.size() == log.ephemerides.size());

  // The carrier phase tracker over the epochs: every difference names a candidate of its epoch, and the
  // counters add up to the differences given.
  wns::gnss::PhaseTracker tracker;
  long given = 0;
  for (const wns::gnss::ObsEpoch& e : obs.epochs) {
    const wns::gnss::CandidateSet cs = wns::gnss::build_candidates(e, nav.ephemerides, wns::gnss::every_signal());
    for (const wns::gnss::PhaseStep& step : tracker.update(cs)) {
      WNS_FUZZ_CHECK(step.candidate < cs.satellites.size() && step.noise_factor >= 1.0);
      ++given;
    }
  }
  WNS_FUZZ_CHECK(given == tracker.counters().differences);
  return 0;
}

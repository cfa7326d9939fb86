#include "inputs.hpp"

#include <wns/gnss/android_raw.hpp>
#include <wns/gnss/ubx_nav.hpp>

#include <cstdio>
#include <iostream>

namespace wns::gnss_cli {

using namespace wns::gnss;

namespace {
constexpr std::size_t kMaxErrorsShown = 20;
}

void report_errors(const std::vector<ParseError>& errors) {
  for (std::size_t i = 0; i < errors.size() && i < kMaxErrorsShown; ++i) {
    std::cerr << "wns-gnss: " << to_string(errors[i]) << "\n";
  }
  if (errors.size() > kMaxErrorsShown) {
    std::cerr << "wns-gnss: ... " << errors.size() - kMaxErrorsShown << " more decoding errors\n";
  }
}

bool load_rinex_nav(const std::string& path, NavFile& nav) {
  nav = read_rinex_nav(path);
  report_errors(nav.errors);
  if (nav.ephemerides.empty()) {
    std::cerr << "wns-gnss: no ephemerides in " << path << "\n";
    return false;
  }
  return true;
}

bool load_ubx(const std::string& path, ObsFile& obs, NavFile& nav) {
  const UbxLog log = read_ubx_log(path);
  report_errors(log.errors);
  const NavDecodeCounters& c = log.counters;
  std::printf("UBX: %zu RAWX epochs, %zu NAV-PVT, %zu ephemerides; GPS LNAV subframes %d passed parity, %d rejected, "
              "%d IODC/IODE mismatches; %d other navigation messages not decoded; %d bad payloads\n",
              log.rawx.size(), log.pvt.size(), log.ephemerides.size(), c.gps_lnav_subframes, c.gps_parity_failures,
              c.gps_iode_mismatches, c.other_messages, c.rejected_frames);
  std::printf("UBX: Galileo I/NAV words %d accepted, %d pages rejected, %d IODnav mismatches, %d ephemerides\n",
              c.gal_inav_words, c.gal_inav_rejected, c.gal_iodnav_mismatches, c.gal_inav_ephemerides);
  std::printf("UBX: GPS CNAV %d accepted, %d rejected, %d ephemerides; Galileo F/NAV %d accepted, %d rejected, "
              "%d ephemerides; BeiDou D1/D2 %d accepted, %d rejected, %d ephemerides; B-CNAV1 %d accepted, "
              "%d rejected, %d ephemerides; %d implausible sets dropped\n",
              c.gps_cnav_messages, c.gps_cnav_rejected, c.gps_cnav_ephemerides, c.gal_fnav_pages, c.gal_fnav_rejected,
              c.gal_fnav_ephemerides, c.bds_subframes, c.bds_rejected, c.bds_ephemerides, c.bds_cnav1_subframes,
              c.bds_cnav1_rejected, c.bds_cnav1_ephemerides, c.ephemerides_rejected);
  for (const Ephemeris& e : log.ephemerides)
    std::printf("  ephemeris %c%02d IODE %.0f toe %.0f\n", e.system, e.prn, e.iode, e.toe_sow_s);
  if (!log.klobuchar_gps.valid)
    std::printf("UBX: no GPS ionosphere parameters (subframe 4 page 18) in the log; ionosphere not modelled\n");
  obs = obs_file_from_ubx(log);
  nav = nav_file_from_ubx(log);
  if (obs.epochs.empty()) {
    std::cerr << "wns-gnss: no observation epochs in " << path << "\n";
    return false;
  }
  if (nav.ephemerides.empty()) {
    std::cerr << "wns-gnss: no ephemerides in " << path << "\n";
    return false;
  }
  return true;
}

bool load_android(const std::string& log_path, const std::string& nav_path, ObsFile& obs, NavFile& nav) {
  AndroidLog log = read_android_log(log_path);
  report_errors(log.errors);
  const AndroidDecodeCounters& c = log.counters;
  std::printf("Android: %ld lines, %ld Raw records, %ld malformed, %ld Raw without a usable header; %ld epochs, "
              "%ld pseudoranges; %ld clock discontinuities\n",
              c.lines, c.raw_records, c.malformed_lines, c.raw_without_header_columns, c.epochs, c.measurements_used,
              c.clock_discontinuities);
  for (const auto& [type, count] : c.skipped_records) std::printf("  skipped %ld %s records\n", count, type.c_str());
  std::printf("  measurements dropped: not GPS %ld, not L1 %ld, no FullBiasNanos %ld, no code lock %ld, "
              "TOW not decoded %ld, ReceivedSvTime uncertainty %ld, no C/N0 %ld, clock fields differ %ld, "
              "implausible range %ld, duplicate %ld, TimeNanos out of order %ld\n",
              c.skipped_constellation, c.skipped_not_l1, c.dropped_no_full_bias, c.dropped_no_code_lock,
              c.dropped_tow_not_decoded, c.dropped_sv_time_uncertainty, c.dropped_no_cn0, c.dropped_clock_mismatch,
              c.dropped_implausible_range, c.dropped_duplicate, c.dropped_epoch_out_of_order);
  if (c.bias_nanos_missing > 0 || c.week_rollovers > 0)
    std::printf("  BiasNanos empty (taken as 0) %ld, week roll-overs corrected %ld\n", c.bias_nanos_missing,
                c.week_rollovers);
  obs = std::move(log.obs);
  if (obs.epochs.empty()) {
    std::cerr << "wns-gnss: no observation epochs in " << log_path << "\n";
    return false;
  }
  return load_rinex_nav(nav_path, nav);
}

}  // namespace wns::gnss_cli

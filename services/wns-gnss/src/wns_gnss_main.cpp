// wns-gnss: single point positioning from RINEX files to RTKLIB .pos, with
// accuracy statistics against a truth position.
#include "cli_options.hpp"

#include <wns/gnss/pos_reader.hpp>
#include <wns/gnss/pos_writer.hpp>
#include <wns/gnss/spp_run.hpp>
#include <wns/gnss/ubx_nav.hpp>
#include <wns/nav/geodesy.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

constexpr std::size_t kMaxErrorsShown = 20;

template <typename Errors>
void report_errors(const Errors& errors) {
  for (std::size_t i = 0; i < errors.size() && i < kMaxErrorsShown; ++i) {
    std::cerr << "wns-gnss: " << wns::gnss::to_string(errors[i]) << "\n";
  }
  if (errors.size() > kMaxErrorsShown) {
    std::cerr << "wns-gnss: ... " << errors.size() - kMaxErrorsShown << " more decoding errors\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wns::gnss;
  std::string error;
  const auto opt = cli::parse_options(argc, argv, error);
  if (!opt) {
    if (!error.empty()) std::cerr << "wns-gnss: " << error << "\n";
    std::cerr << cli::usage();
    return error.empty() ? 0 : 2;
  }
  ObsFile obs;
  NavFile nav;
  std::string obs_name = opt->obs_path;
  std::string nav_name = opt->nav_path;
  if (!opt->ubx_path.empty()) {
    const UbxLog log = read_ubx_log(opt->ubx_path);
    report_errors(log.errors);
    const NavDecodeCounters& c = log.counters;
    std::printf("UBX: %zu RAWX epochs, %zu NAV-PVT, %zu ephemerides; GPS LNAV subframes %d passed parity, %d rejected, "
                "%d IODC/IODE mismatches; %d other navigation messages not decoded; %d bad payloads\n",
                log.rawx.size(), log.pvt.size(), log.ephemerides.size(), c.gps_lnav_subframes, c.gps_parity_failures,
                c.gps_iode_mismatches, c.other_messages, c.rejected_frames);
    std::printf("UBX: Galileo I/NAV words %d accepted, %d pages rejected, %d IODnav mismatches, %d ephemerides\n",
                c.gal_inav_words, c.gal_inav_rejected, c.gal_iodnav_mismatches, c.gal_inav_ephemerides);
    for (const Ephemeris& e : log.ephemerides)
      std::printf("  ephemeris %c%02d IODE %.0f toe %.0f\n", e.system, e.prn, e.iode, e.toe_sow_s);
    if (!log.klobuchar_gps.valid)
      std::printf("UBX: no GPS ionosphere parameters (subframe 4 page 18) in the log; ionosphere not modelled\n");
    obs = obs_file_from_ubx(log);
    nav = nav_file_from_ubx(log);
    obs_name = nav_name = opt->ubx_path;
  } else {
    obs = read_rinex_obs(opt->obs_path);
    nav = read_rinex_nav(opt->nav_path);
    report_errors(obs.errors);
    report_errors(nav.errors);
  }
  if (obs.epochs.empty()) {
    std::cerr << "wns-gnss: no observation epochs in " << obs_name << "\n";
    return 1;
  }
  if (nav.ephemerides.empty()) {
    std::cerr << "wns-gnss: no ephemerides in " << nav_name << "\n";
    return 1;
  }
  SppRunOptions run;
  run.measurements.systems = opt->systems;
  run.solver.elevation_mask_rad = opt->elevation_mask_deg * wns::nav::kDegToRad;
  run.keep_failed_chi2 = opt->keep_failed_chi2;
  const SppRunSummary summary = run_spp(obs, nav, run);

  std::ofstream out(opt->out_path);
  if (!out) {
    std::cerr << "wns-gnss: cannot write " << opt->out_path << "\n";
    return 1;
  }
  PosHeader header;
  header.inputs = opt->ubx_path.empty() ? std::vector<std::string>{opt->obs_path, opt->nav_path}
                                        : std::vector<std::string>{opt->ubx_path};
  header.elevation_mask_deg = opt->elevation_mask_deg;
  header.systems = opt->systems;
  write_pos_header(out, header);
  std::vector<Eigen::Vector3d> positions;
  std::vector<GpsTime> times;
  std::vector<wns::nav::Geodetic> track;
  for (const EpochSolution& s : summary.solutions) {
    PosRecord rec;
    rec.time = s.time;
    rec.r_ecef_m = s.result.r_ecef_m;
    rec.covariance_ned_m2 = s.result.covariance_ned_m2;
    rec.satellites = s.result.satellites_used;
    write_pos_record(out, rec);
    positions.push_back(s.result.r_ecef_m);
    times.push_back(s.time);
    track.push_back(wns::nav::geodetic_from_ecef(s.result.r_ecef_m));
  }
  std::printf("epochs %d, solutions %d, no solution %d, chi-square rejected %d, FDE exclusions %d\n", summary.epochs,
              summary.solved, summary.failed, summary.rejected_chi2, summary.exclusions);

  if (!opt->reference_path.empty()) {
    const PosFile ref = read_pos(opt->reference_path);
    report_errors(ref.errors);
    const TrackErrorStats st = horizontal_errors(times, track, epochs_with_quality(ref, 1));
    std::printf("against the Q = 1 epochs of %s: horizontal RMS %.3f m, median %.3f m, max %.3f m over %d epochs\n",
                opt->reference_path.c_str(), st.horizontal_rms_m, st.horizontal_median_m, st.horizontal_max_m,
                st.epochs);
  }
  bool has_truth = opt->has_truth;
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  if (opt->truth_from_header) {
    if (!obs.header.has_approx_position) {
      std::cerr << "wns-gnss: --truth header: the observation header has no APPROX POSITION XYZ\n";
      return 1;
    }
    truth = obs.header.approx_position_ecef_m;
    has_truth = true;
  } else if (has_truth) {
    truth = wns::nav::ecef_from_geodetic(wns::nav::Geodetic{opt->truth_lat_deg * wns::nav::kDegToRad,
                                                             opt->truth_lon_deg * wns::nav::kDegToRad,
                                                             opt->truth_height_m});
  }
  if (has_truth) {
    const AccuracyStats st = accuracy_against(positions, truth);
    std::printf("horizontal RMS %.3f m, vertical RMS %.3f m, horizontal median %.3f m, max %.3f m\n",
                st.horizontal_rms_m, st.vertical_rms_m, st.horizontal_median_m, st.horizontal_max_m);
    std::printf("mean error north %.3f m, east %.3f m, up %.3f m over %d epochs\n", st.mean_north_m, st.mean_east_m,
                st.mean_up_m, st.epochs);
  }
  return 0;
}

// wns-fuse: the WNS/GPS tightly coupled filter offline over a UBX log and an
// IMU log, written as RTKLIB .pos, scored against an RTK reference.
#include "fuse_options.hpp"
#include "fuse_run.hpp"

#include <wns/fusion/pose_json.hpp>
#include <wns/gnss/pos_writer.hpp>
#include <wns/service/shutdown.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

void print_summary(const wns::fuse::FuseResult& r) {
  const wns::fuse::FuseCounters& c = r.counters;
  const auto& u = r.ubx.counters;
  std::printf("UBX: %zu RAWX epochs, %zu ephemerides; GPS LNAV subframes %d, parity rejected %d\n", r.ubx.rawx.size(),
              r.ubx.ephemerides.size(), u.gps_lnav_subframes, u.gps_parity_failures);
  std::printf("UBX: Galileo I/NAV words %d, pages rejected %d, ephemerides %d\n", u.gal_inav_words, u.gal_inav_rejected,
              u.gal_inav_ephemerides);
  std::printf("IMU: %d steps (mean model step %.2f m), %d lines rejected, %d samples dropped\n", c.steps,
              r.mean_model_step_m, c.imu_lines_rejected, c.imu_samples_dropped);
  std::printf("start: %d fixes averaged, heading %.1f deg (course over %.1f m); %zu poses\n", r.start.fixes_averaged,
              r.start.heading_rad * wns::nav::kRadToDeg, r.start.course_distance_m, r.poses.size());
  std::printf("filter: %d epochs, %d updates, %d pseudoranges used, %d gated out, %d warnings\n", c.epochs, c.updates,
              c.measurements_used, c.measurements_rejected, c.filter_warnings);
  const wns::gnss::PhaseTrackerCounters& t = c.phase_tracker;
  std::printf("carrier phase: %d differences used, %d gated out, %d skipped; tracker: %ld differences, slips: %ld "
              "loss of lock, %ld half cycle, %ld Doppler, %ld geometry-free, %ld ephemeris changed, %ld interval\n",
              c.phase_used, c.phase_rejected, c.phase_skipped, t.differences, t.loss_of_lock, t.half_cycle_changed,
              t.doppler_slips, t.geometry_free_slips, t.ephemeris_changed, t.interval_too_long);
  std::printf("step-length correction %.3f m (scale %.3f), gyro bias %.4f deg/s\n", r.step_length_correction_m,
              r.mean_model_step_m > 0 ? (r.mean_model_step_m - r.step_length_correction_m) / r.mean_model_step_m : 0.0,
              r.gyro_bias_dps);
}

void print_consistency(const char* what, const wns::fuse::FuseScore& s) {
  std::printf("%s: inside the 95%% ellipse %.1f%%, 2-D NEES %.2f, within the protection level %.1f%% (median %.2f m)\n",
              what, 100.0 * s.consistency.coverage_95, s.consistency.nees_mean,
              100.0 * s.consistency.hpl_bound_fraction, s.consistency.hpl_median_m);
}

void print_score(const char* what, const wns::fuse::FuseOptions& o, const wns::fuse::FuseScore& s) {
  std::printf("horizontal RMS against Q = 1: %s %.2f m (median %.2f, max %.2f, %d epochs); "
              "single point, same corrections: %.2f m (%d epochs)\n",
              what, s.all.horizontal_rms_m, s.all.horizontal_median_m, s.all.horizontal_max_m, s.all.epochs,
              s.spp.horizontal_rms_m, s.spp.epochs);
  if (!o.outage.enabled) return;
  std::printf("%s, outage (%d satellites kept, %.0f s): RMS %.2f m, max %.2f m over %d epochs; error %.2f m at its "
              "start, %.2f m at its end; single point has no solution there\n",
              what, o.outage.satellites_kept, o.outage.duration_s, s.outage.horizontal_rms_m, s.outage.horizontal_max_m,
              s.outage.epochs, s.outage_error_at_start_m, s.outage_error_at_end_m);
}

/// The reference itself checked by the log's ranges, and the figures against it moved by what they show.
wns::gnss::ReferenceOffset print_reference_check(const wns::fuse::FuseResult& r,
                                                 const std::vector<wns::gnss::PosEpoch>& truth,
                                                 const wns::fuse::FuseScore& against_truth) {
  print_consistency("against Q = 1", against_truth);
  const wns::gnss::ReferenceOffset c = wns::fuse::reference_check(r, truth);
  if (!c.solved) {
    std::printf("reference check: too few satellites with an ionosphere-free code pair\n");
    return c;
  }
  std::printf(
      "reference check: the ionosphere-free code ranges (%d satellites) put the receiver N %.2f E %.2f U %.2f m "
      "from the reference (%.2f m horizontal; post-fit RMS %.2f m)\n",
      c.satellites, c.neu_m.x(), c.neu_m.y(), c.neu_m.z(), c.horizontal_m(), c.post_fit_rms_m);
  const wns::fuse::FuseScore m = wns::fuse::score_fuse(r, wns::gnss::moved_reference(truth, c.neu_m));
  std::printf("against the reference moved by it: WNS/GPS %.2f m RMS (max %.2f), single point %.2f m\n",
              m.all.horizontal_rms_m, m.all.horizontal_max_m, m.spp.horizontal_rms_m);
  print_consistency("against the moved reference", m);
  return c;
}

/// The smoothed track's figures against the reference, and against it moved by the reference check.
void print_smoothed(const wns::fuse::FuseResult& r, const wns::fuse::FuseOptions& o,
                    const std::vector<wns::gnss::PosEpoch>& truth, const wns::gnss::ReferenceOffset& offset) {
  const wns::fuse::FuseScore s = wns::fuse::score_smoothed(r, truth);
  print_score("smoothed", o, s);
  print_consistency("smoothed, against Q = 1", s);
  if (!offset.solved) return;
  const wns::fuse::FuseScore m = wns::fuse::score_smoothed(r, wns::gnss::moved_reference(truth, offset.neu_m));
  print_score("smoothed, against the moved reference", o, m);
  print_consistency("smoothed, against the moved reference", m);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wns::fuse;
  int cli_status = 0;
  const auto opt = parse_fuse_options(argc, argv, cli_status);
  if (!opt) return cli_status;
  const FuseResult r = run_fuse(*opt);
  for (std::size_t i = 0; i < r.ubx.errors.size() && i < 20; ++i)
    std::cerr << "wns-fuse: " << wns::gnss::to_string(r.ubx.errors[i]) << "\n";
  for (const std::string& n : r.notes) std::printf("%s\n", n.c_str());
  if (!r.ok) {
    std::cerr << "wns-fuse: " << r.error << "\n";
    return r.options_error ? wns::service::kExitConfig : wns::service::kExitInput;
  }
  std::ofstream out(opt->out_path);
  if (!out) {
    std::cerr << "wns-fuse: cannot write " << opt->out_path << "\n";
    return 1;
  }
  wns::gnss::PosHeader h;
  h.program = "wns-fuse";
  h.inputs = {opt->ubx_path, opt->imu_path};
  h.mode = opt->smooth ? "WNS/GPS tightly coupled, fixed-interval smoothed (RTS)" : "WNS/GPS tightly coupled";
  h.elevation_mask_deg = opt->elevation_mask_deg;
  h.ionosphere = "dual-frequency code";
  h.systems = opt->systems;
  wns::gnss::write_pos_header(out, h);
  for (const FusePoint& p : opt->smooth ? r.smoothed_track : r.track) {
    wns::gnss::PosRecord rec;
    rec.time = p.time;
    rec.r_ecef_m = wns::nav::ecef_from_geodetic(p.position);
    rec.covariance_ned_m2.topLeftCorner<2, 2>() = p.covariance_ne_m2;
    rec.quality = 5;
    rec.satellites = p.satellites;
    wns::gnss::write_pos_record(out, rec);
  }
  if (!opt->poses_path.empty()) {
    std::ofstream poses(opt->poses_path);
    for (const wns::fusion::Pose& p : opt->smooth ? r.smoothed_poses : r.poses)
      poses << wns::fusion::pose_json_line(p, r.gps_week);
    if (!poses) {
      std::cerr << "wns-fuse: cannot write " << opt->poses_path << "\n";
      return 1;
    }
  }
  print_summary(r);
  if (opt->smooth)
    std::printf("smoothed: %zu track points, %zu poses; %.1f MB of records spilled\n", r.smoothed_track.size(),
                r.smoothed_poses.size(), static_cast<double>(r.smoother_bytes) / 1e6);
  if (!opt->reference_path.empty()) {
    const wns::gnss::PosFile ref = wns::gnss::read_pos(opt->reference_path);
    const std::vector<wns::gnss::PosEpoch> truth = wns::gnss::epochs_with_quality(ref, 1);
    if (truth.empty()) {
      std::cerr << "wns-fuse: " << opt->reference_path << ": no Q = 1 epoch to score against\n";
      return wns::service::kExitInput;
    }
    const FuseScore s = score_fuse(r, truth);
    print_score("WNS/GPS", *opt, s);
    const wns::gnss::ReferenceOffset offset = print_reference_check(r, truth, s);
    if (opt->smooth) print_smoothed(r, *opt, truth, offset);
  }
  return 0;
}

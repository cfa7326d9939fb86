// wns-gnss: positions from RINEX files, UBX logs or Android GnssLogger logs,
// by single point (--mode spp) or the GNSS-only filter (--mode filter), to
// RTKLIB .pos, with accuracy statistics against a truth position or an RTK
// reference track.
#include "cli_options.hpp"
#include "inputs.hpp"

#include <wns/gnss/gnss_filter_run.hpp>
#include <wns/gnss/pos_reader.hpp>
#include <wns/gnss/pos_writer.hpp>
#include <wns/gnss/reference_offset.hpp>
#include <wns/gnss/spp_run.hpp>
#include <wns/nav/geodesy.hpp>
#include <wns/service/shutdown.hpp>

#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

namespace {

using namespace wns::gnss;

// Either solver, fed one epoch at a time.
class Solver {
 public:
  Solver(const wns::gnss_cli::Options& opt, const NavFile& nav) : opt_(opt), nav_(nav) {}

  /// An empty string when the options are usable, else the reason.
  std::string check() const {
    const std::string e = wns::nav::validate(filter_options().filter);
    if (!e.empty()) return "filter options: " + e;
    const std::string t = validate(filter_options().phase);
    return t.empty() ? t : "carrier phase tracker options: " + t;
  }

  void add(const ObsHeader& header, const ObsEpoch& epoch) {
    const Eigen::Vector3d guess = header.has_approx_position ? header.approx_position_ecef_m : Eigen::Vector3d::Zero();
    if (opt_.mode == "filter") {
      if (!filter_) filter_.emplace(nav_, filter_options(), guess);
      filter_->add(epoch);
    } else {
      if (!spp_) spp_.emplace(nav_, spp_options(), guess);
      spp_->add(epoch);
    }
  }

  bool any_epoch() const { return spp_ || filter_; }

  /// The solutions as .pos records, and prints the run's counters.
  std::vector<PosRecord> records() {
    std::vector<PosRecord> out;
    if (spp_) {
      const SppRunSummary& s = spp_->summary();
      for (const EpochSolution& e : s.solutions) {
        PosRecord rec;
        rec.time = e.time;
        rec.r_ecef_m = e.result.r_ecef_m;
        rec.covariance_ned_m2 = e.result.covariance_ned_m2;
        rec.satellites = e.result.satellites_used;
        out.push_back(rec);
      }
      std::printf("epochs %d, solutions %d, no solution %d, chi-square rejected %d, FDE exclusions %d\n", s.epochs,
                  s.solved, s.failed, s.rejected_chi2, s.exclusions);
    }
    if (filter_) {
      filter_->finish();
      const GnssFilterSummary& s = filter_->summary();
      for (const GnssFilterSolution& e : opt_.smooth ? s.smoothed : s.solutions) {
        PosRecord rec;
        rec.time = e.time;
        rec.r_ecef_m = e.r_ecef_m;
        rec.covariance_ned_m2 = e.covariance_ned_m2;
        rec.satellites = e.satellites_used;
        out.push_back(rec);
      }
      std::printf("epochs %d, solutions %d, no solution %d, starts %d, receiver clock jumps %d, resets %d, drift steps "
                  "%d; pseudoranges used %d, gated out %d; pseudorange rates used %d, gated out %d\n",
                  s.epochs, s.solved, s.no_solution, s.starts, s.clock_jumps, s.clock_resets, s.drift_steps,
                  s.pseudoranges_used, s.pseudoranges_rejected, s.rates_used, s.rates_rejected);
      if (opt_.adapt_noise)
        std::printf("single-frequency noise learned from the innovations: code sigma x %.2f, rate sigma x %.2f\n",
                    std::sqrt(s.code_noise_scale), std::sqrt(s.rate_noise_scale));
      const PhaseTrackerCounters& t = s.phase_tracker;
      std::printf("carrier phase differences used %d, gated out %d; formed %ld; not formed: loss of lock %ld, half "
                  "cycle %ld, Doppler slip %ld, geometry-free slip %ld, new ephemeris %ld, interval %ld\n",
                  s.phase_used, s.phase_rejected, t.differences, t.loss_of_lock, t.half_cycle_changed, t.doppler_slips,
                  t.geometry_free_slips, t.ephemeris_changed, t.interval_too_long);
      for (std::size_t i = 0; i < s.warnings.size() && i < 20; ++i) std::printf("  %s\n", s.warnings[i].c_str());
      if (s.warnings.size() > 20) std::printf("  ... %zu more restarts\n", s.warnings.size() - 20);
    }
    return out;
  }

 private:
  SppRunOptions spp_options() const {
    SppRunOptions run;
    run.measurements = every_signal();
    run.measurements.systems = opt_.systems;
    run.measurements.max_frequencies = opt_.max_frequencies;
    run.solver.elevation_mask_rad = opt_.elevation_mask_deg * wns::nav::kDegToRad;
    run.keep_failed_chi2 = opt_.keep_failed_chi2;
    return run;
  }
  GnssFilterRunOptions filter_options() const {
    GnssFilterRunOptions run;
    run.measurements = every_signal();
    run.measurements.systems = opt_.systems;
    run.measurements.max_frequencies = opt_.max_frequencies;
    run.start.elevation_mask_rad = opt_.elevation_mask_deg * wns::nav::kDegToRad;
    run.epoch.elevation_mask_rad = run.start.elevation_mask_rad;
    run.filter.systems = opt_.systems;
    run.smooth = opt_.smooth;
    run.filter.use_phase_differences = opt_.phase_differences;
    run.filter.adapt_noise = opt_.adapt_noise;
    return run;
  }

  const wns::gnss_cli::Options& opt_;
  const NavFile& nav_;
  std::optional<SppRunner> spp_;
  std::optional<GnssFilterRunner> filter_;
};

// The track's horizontal errors against the Q = 1 epochs of a reference .pos file.
void print_against_reference(const std::string& path, const std::vector<GpsTime>& times,
                             const std::vector<wns::nav::Geodetic>& track) {
  const PosFile ref = read_pos(path);
  wns::gnss_cli::report_errors(ref.errors);
  const TrackErrorStats st = horizontal_errors(times, track, epochs_with_quality(ref, 1));
  std::printf("against the Q = 1 epochs of %s: horizontal RMS %.3f m, median %.3f m, max %.3f m over %d epochs\n",
              path.c_str(), st.horizontal_rms_m, st.horizontal_median_m, st.horizontal_max_m, st.epochs);
}

// The solutions' errors against a known point.
void print_against_truth(const std::vector<Eigen::Vector3d>& positions, const Eigen::Vector3d& truth) {
  const AccuracyStats st = accuracy_against(positions, truth);
  std::printf("horizontal RMS %.3f m, vertical RMS %.3f m, horizontal median %.3f m, max %.3f m\n", st.horizontal_rms_m,
              st.vertical_rms_m, st.horizontal_median_m, st.horizontal_max_m);
  std::printf("mean error north %.3f m, east %.3f m, up %.3f m over %d epochs\n", st.mean_north_m, st.mean_east_m,
              st.mean_up_m, st.epochs);
}

// The truth itself checked by the file's ionosphere-free code ranges (reference_offset.hpp).
void print_reference_check(const wns::gnss_cli::Options& opt, const ObsFile& held, const NavFile& nav,
                           const ReferenceAt& at) {
  // A RINEX file is solved as it is read; the check reads it again, whole.
  const ObsFile whole = held.epochs.empty() && !opt.obs_path.empty() ? read_rinex_obs(opt.obs_path) : ObsFile();
  const ObsFile& obs = held.epochs.empty() ? whole : held;
  const ReferenceOffset c = reference_offsets(obs, nav.ephemerides, at, ReferenceOffsetOptions()).back();
  if (!c.solved) {
    std::printf("reference check: too few satellites with an ionosphere-free code pair\n");
    return;
  }
  std::printf("reference check: the ionosphere-free code ranges (%s, %d satellites) put the receiver N %.2f E %.2f U "
              "%.2f m from it (%.2f m horizontal; post-fit RMS %.2f m)\n",
              c.systems.c_str(), c.satellites, c.neu_m.x(), c.neu_m.y(), c.neu_m.z(), c.horizontal_m(),
              c.post_fit_rms_m);
}

/// The --truth point (given, or the header's), nullopt without one; exit_status set when the header has none.
std::optional<Eigen::Vector3d> truth_point(const wns::gnss_cli::Options& opt, const ObsFile& obs, int& exit_status) {
  if (opt.truth_from_header) {
    if (obs.header.has_approx_position) return obs.header.approx_position_ecef_m;
    std::cerr << "wns-gnss: --truth header: the header of " << opt.obs_path << " has no APPROX POSITION XYZ\n";
    exit_status = wns::service::kExitInput;
    return std::nullopt;
  }
  if (!opt.has_truth) return std::nullopt;
  return wns::nav::ecef_from_geodetic(wns::nav::Geodetic{opt.truth_lat_deg * wns::nav::kDegToRad,
                                                         opt.truth_lon_deg * wns::nav::kDegToRad, opt.truth_height_m});
}

}  // namespace

int main(int argc, char** argv) {
  // Each epoch allocates and frees a few hundred KiB (its candidates and their signals, the filter's
  // blocks). Past 128 KiB free at the heap's top glibc gives the top back to the kernel and faults it in
  // again at the next epoch: on the Nagoya file 1297 brk calls and about 15% of the run. Kept instead.
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  int cli_status = 0;
  const auto opt = wns::gnss_cli::parse_options(argc, argv, cli_status);
  if (!opt) return cli_status;
  ObsFile obs;
  NavFile nav;
  Solver solver(*opt, nav);
  if (const std::string e = solver.check(); !e.empty()) {
    std::cerr << "wns-gnss: " << e << "\n";
    return wns::service::kExitUsage;
  }
  std::vector<std::string> inputs;
  if (!opt->ubx_path.empty() || !opt->android_path.empty()) {
    const bool ok = !opt->ubx_path.empty() ? wns::gnss_cli::load_ubx(opt->ubx_path, obs, nav)
                                           : wns::gnss_cli::load_android(opt->android_path, opt->nav_path, obs, nav);
    if (!ok) return wns::service::kExitInput;
    for (const ObsEpoch& epoch : obs.epochs) solver.add(obs.header, epoch);
    inputs = !opt->ubx_path.empty() ? std::vector<std::string>{opt->ubx_path}
                                    : std::vector<std::string>{opt->android_path, opt->nav_path};
  } else {
    if (!wns::gnss_cli::load_rinex_nav(opt->nav_path, nav)) return wns::service::kExitInput;
    // Epochs are solved as they are read: the file is never held whole.
    obs = stream_rinex_obs(opt->obs_path, [&](const ObsHeader& h, ObsEpoch&& epoch) { solver.add(h, epoch); });
    wns::gnss_cli::report_errors(obs.errors);
    if (!solver.any_epoch()) {
      std::cerr << "wns-gnss: no observation epochs in " << opt->obs_path << "\n";
      return wns::service::kExitInput;
    }
    inputs = {opt->obs_path, opt->nav_path};
  }

  std::ofstream out(opt->out_path);
  if (!out) {
    std::cerr << "wns-gnss: cannot write " << opt->out_path << "\n";
    return 1;
  }
  PosHeader header;
  header.inputs = inputs;
  header.mode = opt->mode == "filter"
                    ? (opt->smooth ? "gnss-only filter, fixed-interval smoothed (RTS)" : "gnss-only filter")
                    : "single";
  header.elevation_mask_deg = opt->elevation_mask_deg;
  header.systems = opt->systems;
  write_pos_header(out, header);
  std::vector<Eigen::Vector3d> positions;
  std::vector<GpsTime> times;
  std::vector<wns::nav::Geodetic> track;
  const std::vector<PosRecord> records = solver.records();  // prints the run's counters once
  for (const PosRecord& rec : records) {
    write_pos_record(out, rec);
    positions.push_back(rec.r_ecef_m);
    times.push_back(rec.time);
    track.push_back(wns::nav::geodetic_from_ecef(rec.r_ecef_m));
  }

  if (!opt->reference_path.empty()) {
    print_against_reference(opt->reference_path, times, track);
    const std::vector<PosEpoch> ref = epochs_with_quality(read_pos(opt->reference_path), 1);
    print_reference_check(*opt, obs, nav, reference_from_pos(ref));
  }
  int exit_status = 0;
  const std::optional<Eigen::Vector3d> truth = truth_point(*opt, obs, exit_status);
  if (exit_status != 0) return exit_status;
  if (records.empty()) {
    std::cerr << "wns-gnss: no epoch of " << inputs.front() << " gave a solution\n";
    return wns::service::kExitInput;
  }
  if (truth) {
    print_against_truth(positions, *truth);
    const wns::nav::Geodetic point = wns::nav::geodetic_from_ecef(*truth);
    print_reference_check(*opt, obs, nav, [&](const GpsTime&) { return std::optional<wns::nav::Geodetic>(point); });
  }
  return 0;
}

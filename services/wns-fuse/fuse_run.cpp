#include "fuse_run.hpp"

#include <wns/fusion/smoothing.hpp>
#include <wns/gnss/log_epochs.hpp>
#include <wns/nav/filter.hpp>
#include <wns/nav/smoother_file.hpp>
#include <wns/pdr/front_end.hpp>
#include <wns/pdr/io/imu_readers.hpp>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <optional>

namespace wns::fuse {

namespace {

using wns::gnss::GpsTime;

std::vector<wns::nav::StepEvent> steps_from_imu(const FuseOptions& o, FuseResult& r) {
  wns::pdr::io::ImuFormat format{};
  wns::pdr::io::parse_format(o.imu_format, format);
  // The alignment the sensor gateway's CSV input makes too (csv.time_offset_s).
  wns::pdr::io::ImuTimeOptions time;
  time.offset_s = o.imu_time_offset_s.value_or(wns::pdr::io::default_time_offset_s(format));
  wns::pdr::io::ImuLog log;
  std::string error;
  if (!wns::pdr::io::read_imu_file(o.imu_path, format, log, error, time)) {
    r.error = o.imu_path + ": " + error;
    return {};
  }
  r.counters.imu_lines_rejected = static_cast<int>(log.issues.size());
  for (std::size_t i = 0; i < log.issues.size() && i < 5; ++i)
    r.notes.push_back(o.imu_path + ":" + std::to_string(log.issues[i].line) + ": " + log.issues[i].message +
                      ", line skipped");
  if (log.samples.empty()) {
    r.error = o.imu_path + ": no valid IMU sample (" + std::to_string(log.issues.size()) + " lines rejected)";
    return {};
  }
  const wns::pdr::WeinbergModel model(o.weinberg_k);
  wns::pdr::FrontEnd fe(wns::pdr::FrontEndOptions{}, model);
  for (const wns::pdr::ImuSample& s : log.samples) fe.process(s);
  fe.finish();
  r.counters.imu_samples_dropped = static_cast<int>(fe.validation().dropped());
  std::vector<wns::nav::StepEvent> steps;
  for (const wns::pdr::StepRecord& s : fe.take_steps()) steps.push_back(s.event);
  if (steps.empty()) r.error = o.imu_path + ": no step detected in " + std::to_string(log.samples.size()) + " samples";
  return steps;
}

/// The satellites kept through the outage: the highest at its start.
void keep_for_outage(const Outage& outage, std::vector<std::pair<char, int>>& kept,
                     std::vector<wns::nav::SatelliteMeasurement>& sats) {
  if (kept.empty()) {
    std::vector<wns::nav::SatelliteMeasurement> by_el = sats;
    std::sort(by_el.begin(), by_el.end(),
              [](const auto& a, const auto& b) { return a.elevation_rad > b.elevation_rad; });
    for (std::size_t j = 0; j < by_el.size() && static_cast<int>(j) < outage.satellites_kept; ++j)
      kept.push_back({by_el[j].system, by_el[j].prn});
    if (kept.empty()) kept.push_back({'\0', -1});  // none kept: the choice is made
  }
  sats.erase(std::remove_if(sats.begin(), sats.end(),
                            [&](const auto& s) {
                              return std::find(kept.begin(), kept.end(), std::make_pair(s.system, s.prn)) == kept.end();
                            }),
             sats.end());
}

bool in_outage(const Outage& outage, double since_first_s) {
  return outage.enabled && since_first_s >= outage.start_s && since_first_s < outage.start_s + outage.duration_s;
}

/// The steps and the usable epochs, in time order (an epoch before a step of the same time).
std::vector<wns::fusion::Input> merged_inputs(const std::vector<wns::nav::StepEvent>& steps,
                                              const wns::gnss::LogEpochs& prepared, const FuseOptions& o) {
  std::vector<wns::fusion::Input> out;
  const double t_first = prepared.epochs.front().time.tow_s;
  std::vector<std::pair<char, int>> kept;
  std::size_t k = 0;
  const auto add_steps_before = [&](double t_s, bool inclusive) {
    for (; k < steps.size() && (inclusive ? steps[k].t_s <= t_s : steps[k].t_s < t_s); ++k) out.push_back(steps[k]);
  };
  for (const wns::gnss::LogEpoch& e : prepared.epochs) {
    if (!e.usable) continue;
    add_steps_before(e.time.tow_s, false);
    wns::nav::GnssEpoch epoch = e.epoch;
    if (in_outage(o.outage, e.time.tow_s - t_first)) {
      keep_for_outage(o.outage, kept, epoch.satellites);
      // The satellites the outage hides lose their carrier too.
      auto& phase = epoch.phase.satellites;
      phase.erase(std::remove_if(phase.begin(), phase.end(),
                                 [&](const wns::nav::PhaseDifference& d) {
                                   return std::find(kept.begin(), kept.end(), std::make_pair(d.system, d.prn)) ==
                                          kept.end();
                                 }),
                  phase.end());
    }
    out.push_back(std::move(epoch));
  }
  add_steps_before(1e300, true);
  return out;
}

// Track point at the epoch: the last step's position carried on at its velocity for at most one step.
FusePoint track_point(const GpsTime& t, const wns::nav::WnsNominal& x, const wns::nav::Mat9& covariance,
                      const wns::nav::LocalFrame& frame, double protection_level_risk) {
  const double dt_s = std::clamp(t.tow_s - x.t_s, 0.0, x.step_duration_s);
  FusePoint p;
  p.time = t;
  p.position = frame.geodetic_from_moved(x.d_ne_m + x.v_ne_mps * dt_s);
  p.covariance_ne_m2 = covariance.topLeftCorner<2, 2>();
  p.protection_level_m = wns::nav::protection_level_m(p.covariance_ne_m2, protection_level_risk);
  return p;
}

/// The smoothed track and poses: each track point from its node's smoothed state.
void smooth_track(const FuseOptions& o, const wns::fusion::Wearer& wearer, wns::nav::SmootherStore& store,
                  FuseResult& r) {
  const wns::fusion::SmoothedWalk walk = wns::fusion::smooth_walk(*wearer.filter(), store);
  if (!walk.ok) {
    r.error = "smoothing: " + walk.error;
    return;
  }
  const wns::nav::LocalFrame& frame = wearer.filter()->frame();
  for (const FusePoint& p : r.track) {
    FusePoint s =
        track_point(p.time, walk.nominal[p.node], walk.covariance[p.node], frame, o.filter.protection_level_risk);
    s.satellites = p.satellites;
    s.in_outage = p.in_outage;
    s.node = p.node;
    r.smoothed_track.push_back(s);
  }
  int left_out = 0;
  r.smoothed_poses = wns::fusion::smoothed_poses(r.poses, walk, frame, o.filter.protection_level_risk, left_out);
  if (left_out > 0)
    r.notes.push_back("smoothing: " + std::to_string(left_out) + " poses before the filter's start left out");
}

/// The inputs through one wearer of the fusion engine: its poses and a track point per epoch.
void run_wearer(const FuseOptions& o, const std::vector<wns::fusion::Input>& inputs, double t_first_s, FuseResult& r) {
  wns::fusion::EngineOptions eo;
  eo.filter = o.filter;
  eo.unknown_start = wns::fusion::StartMethod::kWalk;
  eo.walk_start = o.walk_start;
  wns::fusion::Wearer wearer("wns-fuse", eo);
  std::optional<wns::nav::FileSmootherStore> store;
  if (o.smooth) {
    store.emplace(o.smoother_directory);
    if (!store->ok()) {
      r.error = store->open_error();
      return;
    }
    wearer.record_for_smoothing(&*store);
  }
  wearer.set_epoch_observer(
      [&](const wns::nav::GnssEpoch& e, const wns::nav::UpdateReport& u, const wns::nav::WnsGpsFilter& filter) {
        ++r.counters.epochs;
        r.counters.phase_used += u.phase_used;
        r.counters.phase_rejected += u.phase_rejected;
        r.counters.phase_skipped += u.phase_skipped;
        FusePoint p = track_point(GpsTime{r.gps_week, e.t_s}, filter.nominal(), filter.covariance(), filter.frame(),
                                  o.filter.protection_level_risk);
        p.satellites = static_cast<int>(e.satellites.size());
        p.in_outage = in_outage(o.outage, e.t_s - t_first_s);
        p.node = store ? store->size() : 0;
        r.track.push_back(p);
      });
  const auto keep = [&](std::vector<wns::fusion::Pose> poses) {
    r.poses.insert(r.poses.end(), poses.begin(), poses.end());
  };
  for (const wns::fusion::Input& in : inputs) keep(wearer.add(in));
  keep(wearer.flush());
  const wns::fusion::Status st = wearer.status();
  r.counters.updates = static_cast<int>(st.updates);
  r.counters.measurements_used = static_cast<int>(st.measurements_used);
  r.counters.measurements_rejected = static_cast<int>(st.measurements_rejected);
  r.counters.filter_warnings = static_cast<int>(st.warnings);
  if (!wearer.walk_start() || !wearer.filter()) {
    r.error = "start: " + (st.last_warning.empty() ? std::string("the walk gave no start") : st.last_warning);
    return;
  }
  r.start = *wearer.walk_start();
  const wns::nav::NavSolution sol = wearer.filter()->solution();
  r.step_length_correction_m = sol.step_length_correction_m;
  r.gyro_bias_dps = sol.gyro_bias_radps * wns::nav::kRadToDeg;
  if (o.smooth) {
    smooth_track(o, wearer, *store, r);
    r.smoother_bytes = store->bytes();
    if (!r.error.empty()) return;
  }
  r.ok = true;
}

}  // namespace

FuseResult run_fuse(const FuseOptions& o) {
  FuseResult r;
  r.ubx = wns::gnss::read_ubx_log(o.ubx_path);
  if (r.ubx.rawx.empty()) {
    r.error = o.ubx_path + ": no RXM-RAWX epochs";
    return r;
  }
  if (r.ubx.ephemerides.empty()) {
    r.error = o.ubx_path + ": no complete broadcast ephemeris in the log";
    return r;
  }
  wns::gnss::LogEpochOptions lo;
  lo.systems = o.systems;
  lo.elevation_mask_deg = o.elevation_mask_deg;
  lo.phase_differences = o.filter.use_phase_differences;
  const wns::gnss::LogEpochs prepared = wns::gnss::prepare_log_epochs(r.ubx, lo);
  r.notes = prepared.notes;
  r.counters.ionosphere_samples_rejected = prepared.counters.ionosphere_samples_rejected;
  r.counters.spp_failures = prepared.counters.spp_failures;
  r.counters.below_mask = prepared.counters.below_mask;
  r.counters.without_ionosphere = prepared.counters.without_ionosphere;
  r.counters.phase_tracker = prepared.counters.phase_tracker;
  for (const wns::gnss::LogEpoch& e : prepared.epochs) {
    if (e.has_fix) r.spp.push_back(SppFix{e.time, e.fix.r_ecef_m, e.fix.clock_bias_m});
  }
  r.counters.spp_fixes = static_cast<int>(r.spp.size());
  r.gps_week = prepared.epochs.front().time.week;

  const std::vector<wns::nav::StepEvent> steps = steps_from_imu(o, r);
  if (!r.error.empty()) return r;
  r.counters.steps = static_cast<int>(steps.size());
  for (const auto& s : steps)
    r.mean_model_step_m += s.length_m / std::max<double>(1.0, static_cast<double>(steps.size()));
  const std::vector<std::string> bad = wns::nav::validate(o.filter);
  if (!bad.empty()) {
    r.error = "filter options: " + bad.front();
    r.options_error = true;
    return r;
  }
  r.inputs = merged_inputs(steps, prepared, o);
  run_wearer(o, r.inputs, prepared.epochs.front().time.tow_s, r);
  return r;
}

namespace {

FuseScore::Consistency consistency(const FuseResult& r, const std::vector<wns::gnss::PosEpoch>& reference,
                                   bool outage_only) {
  FuseScore::Consistency c;
  const double inside_95 = -2.0 * std::log(0.05);  // chi2_2(0.95)
  std::vector<double> hpl;
  int inside = 0;
  int bounded = 0;
  for (const FusePoint& x : r.track) {
    if (outage_only && !x.in_outage) continue;
    const auto ref = wns::gnss::interpolate_pos(reference, x.time);
    if (!ref) continue;
    // Error north and east in the frame of the reference point.
    const wns::nav::LocalFrame at_ref(*ref);
    const Eigen::Vector2d e = at_ref.moved_from_geodetic(x.position);
    const double nees = e.dot(x.covariance_ne_m2.ldlt().solve(e));
    ++c.epochs;
    c.nees_mean += nees;
    if (nees <= inside_95) ++inside;
    if (e.norm() <= x.protection_level_m) ++bounded;
    hpl.push_back(x.protection_level_m);
  }
  if (c.epochs == 0) return c;
  c.nees_mean /= c.epochs;
  c.coverage_95 = static_cast<double>(inside) / c.epochs;
  c.hpl_bound_fraction = static_cast<double>(bounded) / c.epochs;
  std::nth_element(hpl.begin(), hpl.begin() + static_cast<std::ptrdiff_t>(hpl.size() / 2), hpl.end());
  c.hpl_median_m = hpl[hpl.size() / 2];
  return c;
}

}  // namespace

FuseScore score_smoothed(const FuseResult& r, const std::vector<wns::gnss::PosEpoch>& reference) {
  FuseResult smoothed;
  smoothed.track = r.smoothed_track;
  smoothed.spp = r.spp;
  return score_fuse(smoothed, reference);
}

FuseScore score_fuse(const FuseResult& r, const std::vector<wns::gnss::PosEpoch>& reference) {
  FuseScore s;
  s.consistency = consistency(r, reference, false);
  s.outage_consistency = consistency(r, reference, true);
  std::vector<GpsTime> t, to;
  std::vector<wns::nav::Geodetic> p, po;
  for (const FusePoint& x : r.track) {
    t.push_back(x.time);
    p.push_back(x.position);
    if (x.in_outage) {
      to.push_back(x.time);
      po.push_back(x.position);
    }
  }
  s.all = wns::gnss::horizontal_errors(t, p, reference);
  s.outage = wns::gnss::horizontal_errors(to, po, reference);
  auto error_at = [&](std::size_t i) {
    const auto ref = wns::gnss::interpolate_pos(reference, r.track[i].time);
    return ref ? wns::gnss::horizontal_distance_m(r.track[i].position, *ref) : -1.0;
  };
  for (std::size_t i = 0; i < r.track.size(); ++i) {
    if (r.track[i].in_outage && (i == 0 || !r.track[i - 1].in_outage)) s.outage_error_at_start_m = error_at(i);
    if (r.track[i].in_outage && (i + 1 == r.track.size() || !r.track[i + 1].in_outage))
      s.outage_error_at_end_m = error_at(i);
  }
  std::vector<GpsTime> ts;
  std::vector<wns::nav::Geodetic> ps;
  for (const SppFix& f : r.spp) {
    ts.push_back(f.time);
    ps.push_back(wns::nav::geodetic_from_ecef(f.r_ecef_m));
  }
  s.spp = wns::gnss::horizontal_errors(ts, ps, reference);
  return s;
}

wns::gnss::ReferenceOffset reference_check(const FuseResult& r, const std::vector<wns::gnss::PosEpoch>& reference) {
  const wns::gnss::ObsFile obs = wns::gnss::obs_file_from_ubx(r.ubx);
  return wns::gnss::reference_offsets(obs, r.ubx.ephemerides, wns::gnss::reference_from_pos(reference),
                                      wns::gnss::ReferenceOffsetOptions())
      .back();
}

}  // namespace wns::fuse

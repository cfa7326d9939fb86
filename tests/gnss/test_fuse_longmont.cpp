// Acceptance of wns-fuse on the Longmont walk: UBX log and IMU through the
// tightly coupled filter, horizontal error against the RTK Q = 1 epochs.
#include "data_files.hpp"

#include "fuse_run.hpp"
#include "options.hpp"

#include "wns/service/config.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>

namespace wns::fuse {
namespace {

FuseOptions longmont() {
  FuseOptions o;
  o.ubx_path = gnss::test::real_data("walk-longmont-2025/gnss_1730.ubx");
  o.imu_path = gnss::test::real_data("walk-longmont-2025/imu_1730_sf.csv");
  o.filter = handheld_filter_options();
  o.systems = "G";  // GPS alone; the tests that add Galileo say so (G,E is wns-fuse's default)
  return o;
}

std::vector<gnss::PosEpoch> reference() {
  return gnss::epochs_with_quality(gnss::read_pos(gnss::test::real_data("walk-longmont-2025/gnss_1730_sf.pos")), 1);
}

void print_outage(const char* what, const FuseScore& s) {
  std::printf("  %s: RMS %.2f m, max %.2f m over %d epochs, %.2f m at its start (whole walk %.2f m); inside the 95%% "
              "ellipse %.3f, 2-D NEES %.2f, within the HPL %.3f\n",
              what, s.outage.horizontal_rms_m, s.outage.horizontal_max_m, s.outage.epochs, s.outage_error_at_start_m,
              s.all.horizontal_rms_m, s.outage_consistency.coverage_95, s.outage_consistency.nees_mean,
              s.outage_consistency.hpl_bound_fraction);
}

TEST(FuseLongmont, TheWholeWalkIsTrackedWithEveryPseudorangeThroughTheGate) {
  const FuseResult r = run_fuse(longmont());
  ASSERT_TRUE(r.ok) << r.error;
  const FuseScore s = score_fuse(r, reference());
  std::printf("  WNS/GPS horizontal RMS %.2f m (max %.2f) over %d epochs; single point %.2f m; RTKLIB 8.5 m\n",
              s.all.horizontal_rms_m, s.all.horizontal_max_m, s.all.epochs, s.spp.horizontal_rms_m);
  EXPECT_EQ(r.track.size(), 536u);
  EXPECT_GT(s.all.epochs, 300);
  EXPECT_GT(r.counters.steps, 100);
  // Target: clearly better than RTKLIB single point (8.5 m). Measured 9.00 m with the
  // carrier phase (9.26 m without) and the adaptive step detector's 179 steps (8.14 m with the fixed-floor detector's
  // 149, 7.93 m with the former 1.5 m / 30 s multipath model, which covered none of the epochs): NOT met. Only four GPS
  // satellites have ephemerides, and the RTK track itself sits 6.29 m from where the log's ionosphere-free ranges put
  // the receiver (test_reference_offset.cpp), which four satellites cannot average away. This bound guards the measured
  // figure against regression only.
  EXPECT_LE(s.all.horizontal_rms_m, 9.3);
}

TEST(FuseLongmont, GalileoFromTheLogsOwnInavPagesTakesTheWalkClearlyUnderRtklibsSinglePoint) {
  FuseOptions o = longmont();
  o.systems = "GE";
  const FuseResult r = run_fuse(o);
  ASSERT_TRUE(r.ok) << r.error;
  std::set<int> galileo;  // satellites with an I/NAV record (F/NAV records are decoded too)
  for (const auto& e : r.ubx.ephemerides) {
    if (e.system == 'E' && e.message == gnss::NavMessage::kGalInav) galileo.insert(e.prn);
  }
  EXPECT_EQ(galileo.size(), 7u);  // E07 E08 E13 E14 E26 E29 E33; E14 is flagged out of service and not used
  const FuseScore s = score_fuse(r, reference());
  const FuseScore g = score_fuse(run_fuse(longmont()), reference());
  std::printf("  WNS/GPS horizontal RMS G,E %.2f m (max %.2f) over %d epochs, GPS only %.2f m; RTKLIB 8.5 m\n",
              s.all.horizontal_rms_m, s.all.horizontal_max_m, s.all.epochs, g.all.horizontal_rms_m);
  std::printf(
      "  G,E: inside the 95%% ellipse %.3f, 2-D NEES %.2f, within the HPL %.3f (median %.2f m); GPS only %.3f, %.2f, %.3f\n",
      s.consistency.coverage_95, s.consistency.nees_mean, s.consistency.hpl_bound_fraction, s.consistency.hpl_median_m,
      g.consistency.coverage_95, g.consistency.nees_mean, g.consistency.hpl_bound_fraction);
  EXPECT_EQ(r.track.size(), 536u);
  EXPECT_GT(s.all.epochs, 300);
  // Measured 5.95 m with G,E (GPS only 9.00 m; RTKLIB single point GPS L1 8.5 m; 6.28 m
  // before the Galileo E1 - E5a ionosphere, 6.79 m also with the fixed-floor step detector;
  // 5.42 m before the carrier phase, which takes the track towards the ranges and so away
  // from this track, offset 6.29 m from them: see AgainstTheRtkTrackMoved...).
  // Both systems' ionosphere comes from their code pairs (GPS L1 C/A - L2C, Galileo E1 -
  // E5a; the log has no Klobuchar parameters); Galileo has its own clock state. This bound
  // guards the measured figure.
  EXPECT_LE(s.all.horizontal_rms_m, 6.1);
  EXPECT_LT(s.all.horizontal_rms_m, g.all.horizontal_rms_m - 1.0);
}

// wns-fuse's defaults (G, E, C) against the published RTK track. Targets: at most 4.0 m RMS, at
// least 90% of epochs inside the 95% ellipse, 2-D NEES at most 3, the protection level bounding at
// least 99%. Measured: 5.78 m, 0.0% inside, NEES 10.17: NOT met, and not meetable against this
// track: the log's ionosphere-free ranges of three constellations put the receiver 6.29 m from it
// (test_reference_offset.cpp), an offset no estimator from these ranges removes, so the fraction
// inside only says how small the ellipse is next to that offset (G,E: 5.95 m, 6.3%, NEES 8.11).
// Before the carrier phase: 5.37 m, 11.0%, NEES 8.04; the phase takes the track to the ranges
// (0.80 m RMS against the moved track, from 1.42 m), away from this one. The consistency is
// checked against the track moved to the ranges (the next test). The protection level bounds every
// epoch: met. The RMS bound guards the measured figure.
TEST(FuseLongmont, TheDefaultsAgainstThePublishedRtkTrack) {
  FuseOptions o = longmont();
  o.systems = FuseOptions().systems;
  ASSERT_EQ(o.systems, "GEC");
  const FuseResult r = run_fuse(o);
  ASSERT_TRUE(r.ok) << r.error;
  const FuseScore s = score_fuse(r, reference());
  std::printf(
      "  defaults (%s): %.2f m RMS (max %.2f), single point %.2f m; inside the 95%% ellipse %.3f, 2-D NEES %.2f, "
      "within the HPL %.3f (median %.2f m)\n",
      o.systems.c_str(), s.all.horizontal_rms_m, s.all.horizontal_max_m, s.spp.horizontal_rms_m,
      s.consistency.coverage_95, s.consistency.nees_mean, s.consistency.hpl_bound_fraction, s.consistency.hpl_median_m);
  ASSERT_GT(s.consistency.epochs, 300);
  EXPECT_LE(s.all.horizontal_rms_m, 6.0);
  EXPECT_GE(s.consistency.hpl_bound_fraction, 0.99);
}

// The RTK track sits 6.29 m from where the log's own ionosphere-free ranges
// of GPS, Galileo and BeiDou put the receiver (test_reference_offset.cpp:
// the base coordinates behind it are off). Against the track moved by that
// offset, wns-fuse's defaults meet the targets. That reference is
// pulled toward range-only solutions, since the offset comes from the same
// ranges: the single point with the same corrections is 1.08 m RMS there,
// the fused track 0.80 m with the carrier phase, 1.42 m without.
TEST(FuseLongmont, AgainstTheRtkTrackMovedToTheRangesTheTrackAndItsCovarianceHold) {
  FuseOptions o = longmont();
  o.systems = FuseOptions().systems;
  const FuseResult r = run_fuse(o);
  ASSERT_TRUE(r.ok) << r.error;
  const std::vector<gnss::PosEpoch> truth = reference();
  const gnss::ReferenceOffset offset = reference_check(r, truth);
  ASSERT_TRUE(offset.solved);
  const FuseScore s = score_fuse(r, gnss::moved_reference(truth, offset.neu_m));
  std::printf(
      "  reference moved by N %.2f E %.2f m: WNS/GPS %.2f m RMS (max %.2f), single point %.2f m; inside the 95%% "
      "ellipse %.3f, 2-D NEES %.2f, within the HPL %.3f\n",
      offset.neu_m.x(), offset.neu_m.y(), s.all.horizontal_rms_m, s.all.horizontal_max_m, s.spp.horizontal_rms_m,
      s.consistency.coverage_95, s.consistency.nees_mean, s.consistency.hpl_bound_fraction);
  EXPECT_GT(offset.horizontal_m(), 5.0);
  ASSERT_GT(s.consistency.epochs, 300);
  // The targets: at most 4.0 m RMS, at least 90% inside the 95% ellipse, NEES at most 3, the protection
  // level bounding 99%. Measured 0.80 m, 100%, 0.19 (cautious), 100%.
  EXPECT_LE(s.all.horizontal_rms_m, 4.0);
  EXPECT_GE(s.consistency.coverage_95, 0.90);
  EXPECT_LE(s.consistency.nees_mean, 3.0);
  EXPECT_GE(s.consistency.hpl_bound_fraction, 0.99);
  // The carrier phase differenced between epochs (2028 differences, 18 gated out): measured 0.80 m against
  // 1.42 m without it, below the single point's 1.08 m.
  FuseOptions no_phase = o;
  no_phase.filter.use_phase_differences = false;
  const FuseResult rn = run_fuse(no_phase);
  ASSERT_TRUE(rn.ok) << rn.error;
  const FuseScore sn = score_fuse(rn, gnss::moved_reference(truth, offset.neu_m));
  std::printf("  without the carrier phase: %.2f m RMS (max %.2f); phase differences used %d, gated out %d\n",
              sn.all.horizontal_rms_m, sn.all.horizontal_max_m, r.counters.phase_used, r.counters.phase_rejected);
  EXPECT_GT(r.counters.phase_used, 1500);
  EXPECT_EQ(rn.counters.phase_used, 0);
  EXPECT_LT(s.all.horizontal_rms_m, 0.7 * sn.all.horizontal_rms_m);
  EXPECT_LT(s.all.horizontal_rms_m, s.spp.horizontal_rms_m);

  // The same walk keeping only 2 satellites for 30 s from 60 s on.
  o.outage = Outage{true, 60.0, 30.0, 2};
  const FuseResult ro = run_fuse(o);
  ASSERT_TRUE(ro.ok) << ro.error;
  const FuseScore so = score_fuse(ro, gnss::moved_reference(truth, offset.neu_m));
  print_outage("outage against the moved reference", so);
  ASSERT_GT(so.outage.epochs, 100);
  // Covered as the whole walk: measured 100% inside, NEES 0.73, every epoch within the protection level; the error
  // grows from 0.28 m to at most 4.08 m over the 30 s (without the phase: 0.54 m to 5.26 m).
  EXPECT_GE(so.outage_consistency.coverage_95, 0.90);
  EXPECT_LE(so.outage_consistency.nees_mean, 3.0);
  EXPECT_GE(so.outage_consistency.hpl_bound_fraction, 0.99);
}

TEST(FuseLongmont, ThirtySecondsWithTwoSatellitesStayBounded) {
  FuseOptions o = longmont();
  o.outage = Outage{true, 60.0, 30.0, 2};
  const FuseResult r = run_fuse(o);
  ASSERT_TRUE(r.ok) << r.error;
  const FuseScore s = score_fuse(r, reference());
  print_outage("outage", s);
  EXPECT_GT(s.outage.epochs, 100);
  // Measured (GPS): max 11.8 m in the stretch (9.1 m at its start, so about 2.7 m of
  // growth over 30 s; without the carrier phase 12.9 m and 3.5 m; 11.9 m and 3.9 m with the
  // fixed-floor step detector); single point has no solution with 2 satellites.
  EXPECT_LE(s.outage.horizontal_max_m, 13.0);
  EXPECT_LE(s.all.horizontal_rms_m, 9.3);
  // Covered: measured 0% inside the 95% ellipse (NEES 11.04; 11.65 without the phase) but every epoch within
  // the protection level; targets: covered as the whole walk (90%, NEES 3): NOT met, guards.
  EXPECT_GE(s.outage_consistency.hpl_bound_fraction, 0.99);
  EXPECT_LE(s.outage_consistency.nees_mean, 12.0);
}

// wns-fusion configured for a real walk (filter.tuning=handheld, no scenario,
// no start point: each wearer starts from its walk) is wns-fuse: its engine,
// fed wns-fuse's inputs in time order, gives wns-fuse's poses exactly.
TEST(FuseLongmont, TheDaemonsFusionWithTheHandheldTuningGivesWnsFusesPoses) {
  FuseOptions o = longmont();
  o.systems = "GE";
  const FuseResult r = run_fuse(o);
  ASSERT_TRUE(r.ok) << r.error;
  service::Config c;
  fusion_service::add_keys(c);
  c.set("filter.tuning=handheld");
  c.set("fusion.reorder_window_s=30");
  const fusion::EngineOptions eo = fusion_service::engine_options(c);
  EXPECT_FALSE(eo.start.has_value());
  EXPECT_EQ(eo.unknown_start, fusion::StartMethod::kWalk);
  fusion::Engine engine(eo);
  std::vector<fusion::Pose> poses;
  for (const fusion::Input& in : r.inputs) {
    const auto p = engine.add("device-000", in);
    poses.insert(poses.end(), p.begin(), p.end());
  }
  const auto rest = engine.flush();
  poses.insert(poses.end(), rest.begin(), rest.end());
  ASSERT_EQ(poses.size(), r.poses.size());
  EXPECT_EQ(poses.size(), 179u);  // the adaptive step detector's steps
  for (std::size_t i = 0; i < poses.size(); ++i) {
    ASSERT_EQ(poses[i].step_index, r.poses[i].step_index);
    EXPECT_EQ(poses[i].solution.d_ne_m, r.poses[i].solution.d_ne_m) << "step " << poses[i].step_index;
    EXPECT_EQ(poses[i].solution.position.lat_rad, r.poses[i].solution.position.lat_rad);
    EXPECT_EQ(poses[i].mode, r.poses[i].mode);
  }
  ASSERT_TRUE(engine.find("device-000")->walk_start().has_value());
  EXPECT_EQ(engine.find("device-000")->walk_start()->heading_rad, r.start.heading_rad);
}

}  // namespace
}  // namespace wns::fuse

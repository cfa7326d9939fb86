// The GNSS-only filter with the carrier phase differenced between epochs, on
// the three files that carry it: Nagoya (mosaic-X5, 1 s), GEONET 0759
// (Trimble 5700, 30 s) and the Longmont walk (u-blox RXM-RAWX, 4 Hz), each
// with the defaults of wns-gnss --mode filter, against the run without the
// phase: accuracy, and the 95% ellipse and 2-D NEES of the published
// covariance against the truth (Longmont: the RTK track moved to the ranges,
// reference_offset.hpp).
#include "data_files.hpp"
#include "filter_score.hpp"

#include <wns/gnss/gnss_filter_run.hpp>
#include <wns/gnss/pos_reader.hpp>
#include <wns/gnss/reference_offset.hpp>
#include <wns/gnss/ubx_nav.hpp>
#include <wns/nav/geodesy.hpp>

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

namespace wns::gnss {
namespace {

using test::fixed;
using test::real_data;
using test::score;
using test::Score;
using test::TruthAt;

GnssFilterRunOptions defaults(bool phase) {
  GnssFilterRunOptions o;
  o.measurements = every_signal();
  o.filter.systems = o.measurements.systems;
  o.filter.use_phase_differences = phase;
  return o;
}

struct Pair {
  GnssFilterSummary with;
  Score with_score;
  Score without_score;
};

Pair run_both(const ObsFile& obs, const NavFile& nav, const TruthAt& truth, const char* name) {
  Pair p;
  p.with = run_gnss_filter(obs, nav, defaults(true));
  p.with_score = score(p.with, truth);
  p.without_score = score(run_gnss_filter(obs, nav, defaults(false)), truth);
  const PhaseTrackerCounters& c = p.with.phase_tracker;
  std::printf("%s: with the phase %.3f m RMS, %.3f inside the 95%% ellipse, NEES %.2f; without %.3f m, %.3f, %.2f "
              "(%d epochs); differences used %d, gated out %d; not formed: lock %ld, half cycle %ld, Doppler %ld, "
              "geometry-free %ld, ephemeris %ld\n",
              name, p.with_score.rms_m, p.with_score.inside_95, p.with_score.nees, p.without_score.rms_m,
              p.without_score.inside_95, p.without_score.nees, p.with_score.epochs, p.with.phase_used,
              p.with.phase_rejected, c.loss_of_lock, c.half_cycle_changed, c.doppler_slips, c.geometry_free_slips,
              c.ephemeris_changed);
  return p;
}

/// At most max_rms_m, below max_ratio of the run without the phase, and covered: at least 90% of epochs
/// inside the 95% ellipse, 2-D NEES at most 3 (the targets of issue "real receivers used fully").
void expect_better_and_covered(const Pair& p, double max_rms_m, double max_ratio) {
  EXPECT_LE(p.with_score.rms_m, max_rms_m);
  EXPECT_LT(p.with_score.rms_m, max_ratio * p.without_score.rms_m);
  EXPECT_GE(p.with_score.inside_95, 0.90);
  EXPECT_LE(p.with_score.nees, 3.0);
}

TEST(PhaseAcceptance, NagoyaTheDifferencesImproveTheFilterAndItsEllipseHolds) {
  const ObsFile obs = read_rinex_obs(real_data(test::kNagoyaObs));
  const NavFile nav = read_rinex_nav(real_data(test::kNagoyaNav));
  const Pair p = run_both(obs, nav,
                          fixed(wns::nav::ecef_from_geodetic(wns::nav::Geodetic{
                              35.13469901 * wns::nav::kDegToRad, 136.97757549 * wns::nav::kDegToRad, 104.8626})),
                          "Nagoya");
  EXPECT_EQ(p.with_score.epochs, 301);
  EXPECT_GT(p.with.phase_used, 10000);
  // Measured 0.652 m, 100% inside, NEES 1.12; without the phase 1.038 m.
  expect_better_and_covered(p, 0.70, 0.8);
}

// A single-frequency receiver (GPS L1 alone): its epochs with phase differences take the point solver's model,
// where each satellite's persistent errors are states, and not the broadcast-model path.
TEST(PhaseAcceptance, NagoyaGpsL1AloneTheDifferencesImproveTheFilterAndItsEllipseHolds) {
  const ObsFile obs = read_rinex_obs(real_data(test::kNagoyaObs));
  const NavFile nav = read_rinex_nav(real_data(test::kNagoyaNav));
  const Eigen::Vector3d truth = wns::nav::ecef_from_geodetic(
      wns::nav::Geodetic{35.13469901 * wns::nav::kDegToRad, 136.97757549 * wns::nav::kDegToRad, 104.8626});
  GnssFilterRunOptions with;  // GPS L1
  ASSERT_EQ(with.measurements.max_frequencies, 1);
  GnssFilterRunOptions without = with;
  without.filter.use_phase_differences = false;
  const GnssFilterSummary f = run_gnss_filter(obs, nav, with);
  const Score s = score(f, fixed(truth));
  const Score s0 = score(run_gnss_filter(obs, nav, without), fixed(truth));
  std::printf("Nagoya GPS L1: with the phase %.3f m RMS, %.3f inside the 95%% ellipse, NEES %.2f; without %.3f m, "
              "%.3f, %.2f; differences used %d\n",
              s.rms_m, s.inside_95, s.nees, s0.rms_m, s0.inside_95, s0.nees, f.phase_used);
  EXPECT_EQ(s.epochs, 301);
  EXPECT_GT(f.phase_used, 2000);
  // Measured 1.899 m, 100% inside, NEES 1.90; without the phase 3.220 m, NEES 4.38.
  EXPECT_LE(s.rms_m, 2.1);
  EXPECT_LT(s.rms_m, 0.7 * s0.rms_m);
  EXPECT_GE(s.inside_95, 0.90);
  EXPECT_LE(s.nees, 3.0);
}

TEST(PhaseAcceptance, GeonetTheDifferencesImproveTheFilterAndItsEllipseHolds) {
  const ObsFile obs = read_rinex_obs(real_data(test::kGeonetObs));
  const NavFile nav = read_rinex_nav(real_data(test::kGeonetNav));
  const Pair p = run_both(obs, nav, fixed(obs.header.approx_position_ecef_m), "GEONET 0759");
  EXPECT_EQ(p.with_score.epochs, 120);
  // Measured 0.684 m, 100% inside, NEES 1.76; without the phase 0.882 m.
  expect_better_and_covered(p, 0.75, 0.85);
}

TEST(PhaseAcceptance, LongmontWalkAgainstTheMovedRtkTrackTheDifferencesImproveTheFilterAndItsEllipseHolds) {
  const UbxLog log = read_ubx_log(real_data("walk-longmont-2025/gnss_1730.ubx"));
  const ObsFile obs = obs_file_from_ubx(log);
  const NavFile nav = nav_file_from_ubx(log);
  const std::vector<PosEpoch> rtk = epochs_with_quality(read_pos(real_data("walk-longmont-2025/gnss_1730_sf.pos")), 1);
  const std::vector<ReferenceOffset> offsets =
      reference_offsets(obs, nav.ephemerides, reference_from_pos(rtk), ReferenceOffsetOptions{});
  ASSERT_FALSE(offsets.empty());
  ASSERT_TRUE(offsets.back().solved);
  const std::vector<PosEpoch> moved = moved_reference(rtk, offsets.back().neu_m);
  const TruthAt truth = [&](const GpsTime& t) -> std::optional<Eigen::Vector3d> {
    const std::optional<wns::nav::Geodetic> g = interpolate_pos(moved, t);
    if (!g) return std::nullopt;
    return wns::nav::ecef_from_geodetic(*g);
  };
  const Pair p = run_both(obs, nav, truth, "Longmont, RTK track moved");
  EXPECT_GT(p.with_score.epochs, 300);
  EXPECT_GT(p.with.phase_used, 5000);
  // Measured 1.19 m, 97.4% inside, NEES 0.84; without the phase 1.56 m.
  expect_better_and_covered(p, 1.3, 0.85);
}

}  // namespace
}  // namespace wns::gnss

#include "wns/nav/range_model.hpp"
#include "wns/sim/generator.hpp"

#include "scenario_text.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wns;

namespace {
sim::Scenario paper(char which) { return sim::load_scenario(test::paper_scenario_path(which)); }
nav::LocalFrame frame_of(const sim::Scenario& s) {
  return nav::LocalFrame({s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m});
}
}  // namespace

TEST(Generator, TheTrueWalkOfPaperAFollowsTable1) {
  const sim::Scenario s = paper('a');
  const nav::LocalFrame frame = frame_of(s);
  const sim::RunData d = sim::generate_run(s, frame, 0, s.seed);
  ASSERT_EQ(d.truth.size(), 500u);
  // Each leg: 20 steps of 0.5, 0.55, 0.6, 0.75, 0.8 m = 64 m; legs N, E, S, E, N.
  EXPECT_NEAR(d.truth[99].d_ne_m.x(), 64.0, 1e-9);
  EXPECT_NEAR(d.truth[199].d_ne_m.y(), 64.0, 1e-9);
  EXPECT_NEAR(d.truth[499].d_ne_m.x(), 64.0, 1e-9);
  EXPECT_NEAR(d.truth[499].d_ne_m.y(), 128.0, 1e-9);
  // Duration: 5 x (20/1.4 + 20/1.6 + 20/1.8 + 20/2.0 + 20/2.2) s.
  const double leg_s = 20 / 1.4 + 20 / 1.6 + 20 / 1.8 + 20 / 2.0 + 20 / 2.2;
  EXPECT_NEAR(d.truth.back().t_s - s.gps_tow_s, 5 * leg_s, 1e-7);  // 500 sums at tow ~3.5e5 s
  EXPECT_NEAR(d.start_heading_rad - d.true_start_heading_rad, 10.0 * nav::kDegToRad, 1e-12);
}

TEST(Generator, PaperBHasSixThenThreeTwoThreeSatellites) {
  const sim::Scenario s = paper('b');
  const sim::RunData d = sim::generate_run(s, frame_of(s), 0, s.seed);
  for (std::size_t j = 0; j < d.epochs.size(); ++j) {
    const double t = d.epochs[j].t_s;
    int leg = 0;
    while (leg + 1 < 5 && d.truth[static_cast<std::size_t>((leg + 1) * 100)].t_s <= t) ++leg;
    const std::size_t expected[] = {6, 6, 3, 2, 3};
    EXPECT_EQ(d.epochs[j].satellites.size(), expected[leg]) << "epoch " << j;
  }
}

TEST(Generator, TheGyroCarriesTheTurnsAndTheBias) {
  const sim::Scenario s = paper('a');
  const sim::RunData d = sim::generate_run(s, frame_of(s), 3, s.seed);
  double heading = d.true_start_heading_rad;
  double duration = 0.0;
  for (const nav::StepEvent& e : d.steps) {
    heading += e.heading_increment_rad;
    duration += e.duration_s;
  }
  // Net turn 0 over the walk; what remains is bias times time plus angle random walk (0.05 deg/rt-s, ~0.8 deg over 280
  // s).
  const double residual = heading - d.true_start_heading_rad - d.gyro_bias_radps * duration;
  EXPECT_LT(std::abs(residual) * nav::kRadToDeg, 4.0);
  EXPECT_GT(std::abs(d.gyro_bias_radps), 0.0);
}

TEST(Generator, BetweenSatelliteDifferencesOfPseudorangeErrorsAreMetreLevel) {
  const sim::Scenario s = paper('a');
  const nav::LocalFrame frame = frame_of(s);
  const sim::RunData d = sim::generate_run(s, frame, 1, s.seed);
  for (std::size_t j = 0; j < d.epochs.size(); j += 17) {
    const nav::Vec3 r_user = frame.ecef_from_moved(d.epoch_truth_d_ne_m[j]);
    const auto& sats = d.epochs[j].satellites;
    const double r0 = nav::range_geometry(sats[0].r_sat_ecef_m, r_user).range_m;
    const double r1 = nav::range_geometry(sats[1].r_sat_ecef_m, r_user).range_m;
    // White 1 m + multipath 1 m each, troposphere residual below 2 m: 10 m is a > 3-sigma bound.
    EXPECT_LT(std::abs((sats[0].pseudorange_m - r0) - (sats[1].pseudorange_m - r1)), 10.0);
  }
}

TEST(Generator, TheSameSeedAndRunGiveTheSameDataAndAnotherRunDoesNot) {
  const sim::Scenario s = paper('b');
  const nav::LocalFrame frame = frame_of(s);
  const sim::RunData a = sim::generate_run(s, frame, 7, 99);
  const sim::RunData b = sim::generate_run(s, frame, 7, 99);
  const sim::RunData c = sim::generate_run(s, frame, 8, 99);
  ASSERT_EQ(a.epochs.size(), b.epochs.size());
  EXPECT_EQ(a.epochs[50].satellites[1].pseudorange_m, b.epochs[50].satellites[1].pseudorange_m);
  EXPECT_EQ(a.steps[123].heading_increment_rad, b.steps[123].heading_increment_rad);
  EXPECT_NE(a.steps[123].length_m, c.steps[123].length_m);
  EXPECT_NE(a.gyro_bias_radps, c.gyro_bias_radps);
}

// The start estimated from a walk (common/fusion walk_start.hpp): known
// answers on a synthetic walk, the reasons it gives none, and the fusion
// engine's wearers starting from it (StartMethod::kWalk) as wns-fuse does,
// with the same poses however the two input streams interleave.
#include "wns/fusion/engine.hpp"
#include "wns/fusion/walk_start.hpp"
#include "wns/nav/spp.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/wearers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace wns;

namespace {

const nav::Geodetic kP0{40.0966 * nav::kDegToRad, -105.1471 * nav::kDegToRad, 1600.0};

// Standing at kP0 for 8 s (fixes at 4 Hz), then walking straight at
// heading_deg, 0.7 m steps every 0.5 s from t = 8.5 s, the fixes on the
// track; the device's heading is off by `gyro_offset_deg` (the WNS turns
// nothing). The receiver clock runs at 100 m + 2 m/s.
struct SyntheticWalk {
  std::vector<fusion::Fix> fixes;
  std::vector<nav::StepEvent> steps;
};

SyntheticWalk straight_walk(double heading_deg, double turn_per_step_deg = 0.0) {
  SyntheticWalk w;
  const nav::LocalFrame frame(kP0);
  const double t0 = 1000.0;
  nav::Vec2 d = nav::Vec2::Zero();
  double heading = heading_deg * nav::kDegToRad;
  std::vector<std::pair<double, nav::Vec2>> track = {{t0, d}};
  for (int k = 1; k <= 40; ++k) {
    nav::StepEvent s;
    s.t_s = t0 + 8.0 + 0.5 * k;
    s.index = static_cast<std::uint64_t>(k);
    s.frequency_hz = 2.0;
    s.duration_s = 0.5;
    s.length_m = 0.7;
    s.heading_increment_rad = turn_per_step_deg * nav::kDegToRad;
    heading += s.heading_increment_rad;
    d += 0.7 * nav::Vec2(std::cos(heading), std::sin(heading));
    track.push_back({s.t_s, d});
    w.steps.push_back(s);
  }
  for (double t = t0; t <= t0 + 28.0; t += 0.25) {
    // The position at the last step before t (the walker moves in steps).
    nav::Vec2 at = track.front().second;
    for (const auto& [ts, dd] : track)
      if (ts <= t) at = dd;
    w.fixes.push_back(fusion::Fix{t, frame.ecef_from_moved(at), 100.0 + 2.0 * (t - t0)});
  }
  return w;
}

TEST(WalkStart, AStraightWalkGivesItsStartPointAndCourse) {
  const SyntheticWalk w = straight_walk(60.0);
  const fusion::WalkStart s = fusion::estimate_walk_start(w.fixes, w.steps, fusion::WalkStartOptions{});
  ASSERT_TRUE(s.ok) << s.error;
  EXPECT_DOUBLE_EQ(s.t0_s, 1000.0);
  // Averaged over the fixes up to 0.5 s before the first step (t <= 1008.0): 33 fixes, all at kP0.
  EXPECT_EQ(s.fixes_averaged, 33);
  EXPECT_NEAR(s.p0.lat_rad, kP0.lat_rad, 1e-9 * nav::kDegToRad);
  EXPECT_NEAR(s.p0.lon_rad, kP0.lon_rad, 1e-9 * nav::kDegToRad);
  EXPECT_NEAR(s.heading_rad, 60.0 * nav::kDegToRad, 1e-6);
  EXPECT_NEAR(s.clock_bias_m, 100.0, 1e-9);
  EXPECT_NEAR(s.clock_drift_mps, 2.0, 1e-9);
  // The course is taken at 6 s after the first step: 11 or 12 steps of 0.7 m.
  EXPECT_GT(s.course_distance_m, 7.0);
  EXPECT_LT(s.course_distance_m, 8.5);
  EXPECT_DOUBLE_EQ(fusion::walk_start_complete_s(1000.0, 1008.5, fusion::WalkStartOptions{}), 1014.5);
}

TEST(WalkStart, TheHeadingTheGyroTurnedIsTakenOffTheCourse) {
  // Turning 3 deg a step from 40 deg: the course bends, the start heading is still 40 deg.
  const SyntheticWalk w = straight_walk(40.0, 3.0);
  const fusion::WalkStart s = fusion::estimate_walk_start(w.fixes, w.steps, fusion::WalkStartOptions{});
  ASSERT_TRUE(s.ok) << s.error;
  // The heading of the first step is 43 deg (the increment comes with it); the
  // fixes of the course's last second stand up to two steps behind the steps
  // counted, on the bend (measured 38.3 deg).
  EXPECT_NEAR(s.heading_rad * nav::kRadToDeg, 40.0, 2.0);
}

TEST(WalkStart, GivesNoStartWithoutFixesStepsACourseFixOrMovement) {
  const SyntheticWalk w = straight_walk(60.0);
  const fusion::WalkStartOptions o;
  EXPECT_EQ(fusion::estimate_walk_start({}, w.steps, o).error, "no single point fix to start from");
  EXPECT_EQ(fusion::estimate_walk_start(w.fixes, {}, o).error, "no steps detected");
  std::vector<fusion::Fix> early(w.fixes.begin(), w.fixes.begin() + 40);  // up to t = 1009.75
  EXPECT_NE(fusion::estimate_walk_start(early, w.steps, o).error.find("for the course"), std::string::npos);
  std::vector<fusion::Fix> standing = w.fixes;
  for (fusion::Fix& f : standing) f.r_ecef_m = standing.front().r_ecef_m;
  EXPECT_NE(fusion::estimate_walk_start(standing, w.steps, o).error.find("moved only"), std::string::npos);
  fusion::WalkStartOptions bad;
  bad.max_hold_s = 5.0;
  ASSERT_FALSE(bad.validate("start").empty());
  EXPECT_NE(bad.validate("start").front().find("start.max_hold_s"), std::string::npos);
}

struct SimWalk {
  sim::Scenario scenario;
  fusion::EngineOptions options;
  sim::RunData data;
};

// Paper B's walker, started from its walk instead of the scenario's start point.
SimWalk paper_b_from_the_walk(double window_s) {
  SimWalk w;
  w.scenario = sim::load_scenario(std::string(WNS_SCENARIO_DIR) + "/paper_b.json");
  for (const sim::FilterSetup& f : sim::default_filters(w.scenario)) {
    if (f.name == "tightly_coupled_multipath") w.options.filter = f.options;
  }
  w.options.unknown_start = fusion::StartMethod::kWalk;
  w.options.reorder_window_s = window_s;
  w.data = sim::simulated_wearers(w.scenario, 1, 0, w.scenario.seed, "w")[0].data;
  return w;
}

// Inputs in time order (an epoch before a step of the same time), each
// stream arriving `epoch_lag_s` (epochs) later than its data time.
std::vector<fusion::Input> arrivals(const sim::RunData& d, double epoch_lag_s) {
  std::vector<std::pair<double, fusion::Input>> keyed;
  for (const nav::GnssEpoch& e : d.epochs) keyed.push_back({e.t_s + epoch_lag_s - 1e-9, e});
  for (const nav::StepEvent& s : d.steps) keyed.push_back({s.t_s, s});
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<fusion::Input> out;
  for (auto& [key, in] : keyed) out.push_back(std::move(in));
  return out;
}

std::vector<fusion::Pose> run(fusion::Engine& engine, const std::vector<fusion::Input>& inputs,
                              std::size_t* before_flush = nullptr) {
  std::vector<fusion::Pose> out;
  for (const fusion::Input& in : inputs) {
    std::vector<fusion::Pose> p = engine.add("w-000", in);
    out.insert(out.end(), p.begin(), p.end());
  }
  if (before_flush) *before_flush = out.size();
  std::vector<fusion::Pose> p = engine.flush();
  out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST(WalkStart, AWearerStartsFromTheEstimateOfItsOwnFixesAndStepsAndPosesEveryStepAfterItsFirstFix) {
  SimWalk w = paper_b_from_the_walk(0.0);
  fusion::Engine engine(w.options);
  const std::vector<fusion::Pose> poses = run(engine, arrivals(w.data, 0.0));
  const fusion::Wearer* wearer = engine.find("w-000");
  ASSERT_NE(wearer, nullptr);
  ASSERT_TRUE(wearer->walk_start().has_value());
  const fusion::WalkStart& got = *wearer->walk_start();

  // The same estimate from the epochs' single point fixes, chained as the wearer chains them.
  std::vector<fusion::Fix> fixes;
  nav::SppOptions spp;
  spp.pseudorange_sigma_m = w.options.filter.pseudorange_sigma_m;
  spp.elevation_weighting = w.options.filter.elevation_weighting;
  for (const nav::GnssEpoch& e : w.data.epochs) {
    const nav::Vec3 guess = fixes.empty() ? nav::Vec3(6378137.0, 0, 0) : fixes.back().r_ecef_m;
    const nav::SppResult f = nav::solve_spp(e, guess, fixes.empty() ? 0.0 : fixes.back().clock_bias_m, spp);
    if (f.ok) fixes.push_back(fusion::Fix{e.t_s, f.r_ecef_m, f.clock_bias_m});
  }
  const fusion::WalkStart want = fusion::estimate_walk_start(fixes, w.data.steps, w.options.walk_start);
  ASSERT_TRUE(want.ok) << want.error;
  EXPECT_EQ(got.t0_s, want.t0_s);
  EXPECT_EQ(got.p0.lat_rad, want.p0.lat_rad);
  EXPECT_EQ(got.p0.lon_rad, want.p0.lon_rad);
  EXPECT_EQ(got.heading_rad, want.heading_rad);
  EXPECT_EQ(got.fixes_averaged, want.fixes_averaged);

  // Against the scenario's truth (measured: 0.2 m and -9.9 deg): the first fix alone (the walk
  // starts 0.7 s in), and the course from the fixes, 1 m pseudoranges, over 6 s of walking.
  const nav::LocalFrame truth(
      nav::Geodetic{w.scenario.lat_deg * nav::kDegToRad, w.scenario.lon_deg * nav::kDegToRad, w.scenario.height_m});
  EXPECT_LT(truth.moved_from_geodetic(got.p0).norm(), 5.0);
  EXPECT_NEAR(std::remainder(got.heading_rad - w.data.true_start_heading_rad, 2 * nav::kPi) * nav::kRadToDeg, 0.0,
              15.0);
  const auto after_t0 = std::count_if(w.data.steps.begin(), w.data.steps.end(),
                                      [&](const nav::StepEvent& s) { return s.t_s > got.t0_s; });
  EXPECT_EQ(poses.size(), static_cast<std::size_t>(after_t0));
  EXPECT_EQ(engine.status().front().mode, fusion::Mode::kTightlyCoupled);
}

TEST(WalkStart, WithAWindowTheFilterTakesBothStreamsInTimeOrderHoweverTheyInterleave) {
  SimWalk in_order = paper_b_from_the_walk(0.0);
  fusion::Engine reference(in_order.options);
  const std::vector<fusion::Pose> want = run(reference, arrivals(in_order.data, 0.0));
  ASSERT_GT(want.size(), 400u);
  for (const double lag_s : {3.0, -3.0}) {  // epochs late, then steps late
    SimWalk w = paper_b_from_the_walk(10.0);
    fusion::Engine engine(w.options);
    std::size_t before_flush = 0;
    const std::vector<fusion::Pose> got = run(engine, arrivals(w.data, lag_s), &before_flush);
    ASSERT_EQ(got.size(), want.size()) << "lag " << lag_s;
    for (std::size_t i = 0; i < got.size(); ++i) {
      ASSERT_EQ(got[i].step_index, want[i].step_index);
      EXPECT_EQ(got[i].solution.d_ne_m, want[i].solution.d_ne_m) << "step " << got[i].step_index;
      EXPECT_EQ(got[i].solution.heading_rad, want[i].solution.heading_rad);
      EXPECT_EQ(got[i].mode, want[i].mode);
    }
    // Released once both streams passed them, not a whole window later: only
    // the last seconds of steps wait for the flush.
    EXPECT_GT(before_flush, got.size() - 10) << "lag " << lag_s;
    EXPECT_EQ(engine.status().front().epochs_rejected, 0u);
  }
}

}  // namespace

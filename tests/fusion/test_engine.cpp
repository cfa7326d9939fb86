#include "wns/fusion/engine.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/wearers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace wns;

namespace {

struct Walk {
  sim::Scenario scenario;
  fusion::EngineOptions options;
  sim::RunData data;
};

Walk paper_b(double window_s = 0.0) {
  Walk w;
  w.scenario = sim::load_scenario(std::string(WNS_SCENARIO_DIR) + "/paper_b.json");
  for (const sim::FilterSetup& f : sim::default_filters(w.scenario)) {
    if (f.name == "tightly_coupled_multipath") w.options.filter = f.options;
  }
  fusion::StartPoint start;
  start.position =
      nav::Geodetic{w.scenario.lat_deg * nav::kDegToRad, w.scenario.lon_deg * nav::kDegToRad, w.scenario.height_m};
  start.heading_rad = (w.scenario.legs[0].heading_deg + w.scenario.errors.initial_heading_error_deg) * nav::kDegToRad;
  w.options.start = start;
  w.options.reorder_window_s = window_s;
  w.data = sim::simulated_wearers(w.scenario, 1, 0, w.scenario.seed, "w")[0].data;
  return w;
}

// Feeds a wearer its steps and epochs in time order; returns the final position error.
double final_error(fusion::Engine& engine, const sim::RunData& d, std::size_t* poses) {
  std::size_t j = 0;
  nav::Vec2 last = nav::Vec2::Zero();
  for (const nav::StepEvent& s : d.steps) {
    for (; j < d.epochs.size() && d.epochs[j].t_s <= s.t_s; ++j) engine.add_epoch("w-000", d.epochs[j]);
    for (const fusion::Pose& p : engine.add_step("w-000", s)) {
      last = p.solution.d_ne_m;
      ++*poses;
    }
  }
  for (const fusion::Pose& p : engine.flush()) {
    last = p.solution.d_ne_m;
    ++*poses;
  }
  return (last - d.truth.back().d_ne_m).norm();
}

}  // namespace

TEST(FusionEngine, OneWearerGivesOnePosePerStepAndTheOfflineAccuracy) {
  Walk w = paper_b();
  fusion::Engine engine(w.options);
  std::size_t poses = 0;
  const double err = final_error(engine, w.data, &poses);
  EXPECT_EQ(poses, 500u);
  const sim::RunScore offline = sim::run_filter({"mp", sim::Aiding::kPseudoranges, w.options.filter}, w.scenario,
                                                nav::LocalFrame(w.options.start->position), w.data);
  EXPECT_NEAR(err, offline.horizontal_error_m.back(), 1e-9);
  const fusion::Status st = engine.status().front();
  EXPECT_EQ(st.mode, fusion::Mode::kTightlyCoupled);
  EXPECT_EQ(st.steps, 500u);
  EXPECT_EQ(st.steps_rejected, 0u);
}

TEST(FusionEngine, TheReorderWindowPutsSwappedStepsBackInOrder) {
  Walk w = paper_b(1.5);
  fusion::Engine engine(w.options);
  std::vector<nav::StepEvent> steps = w.data.steps;
  for (std::size_t k = 10; k + 1 < steps.size(); k += 7) std::swap(steps[k], steps[k + 1]);
  std::size_t poses = 0;
  for (const nav::StepEvent& s : steps) poses += engine.add_step("w-000", s).size();
  poses += engine.flush().size();
  EXPECT_EQ(poses, 500u);
  EXPECT_EQ(engine.status().front().steps_rejected, 0u);
}

TEST(FusionEngine, WithoutAWindowAnOutOfOrderStepIsRejectedAndCounted) {
  Walk w = paper_b(0.0);
  fusion::Engine engine(w.options);
  engine.add_step("w-000", w.data.steps[0]);
  engine.add_step("w-000", w.data.steps[2]);
  EXPECT_TRUE(engine.add_step("w-000", w.data.steps[1]).empty());
  const fusion::Status st = engine.status().front();
  EXPECT_EQ(st.steps_rejected, 1u);
  EXPECT_NE(st.last_warning.find("step 2"), std::string::npos) << st.last_warning;
}

TEST(FusionEngine, AGnssGapTurnsToDeadReckoningAndBack) {
  Walk w = paper_b();
  fusion::Engine engine(w.options);
  std::size_t j = 0;
  std::vector<fusion::Mode> modes;
  for (const nav::StepEvent& s : w.data.steps) {
    for (; j < w.data.epochs.size() && w.data.epochs[j].t_s <= s.t_s; ++j) {
      const double t = w.data.epochs[j].t_s - w.scenario.gps_tow_s;
      if (t > 50.0 && t < 80.0) continue;  // the receiver is silent
      engine.add_epoch("w-000", w.data.epochs[j]);
    }
    for (const fusion::Pose& p : engine.add_step("w-000", s)) {
      if (modes.empty() || modes.back() != p.mode) modes.push_back(p.mode);
    }
  }
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_EQ(modes[0], fusion::Mode::kTightlyCoupled);
  EXPECT_EQ(modes[1], fusion::Mode::kDeadReckoning);
  EXPECT_EQ(modes[2], fusion::Mode::kTightlyCoupled);
}

TEST(FusionEngine, WearersAreKeptApartAndMalformedInputIsCounted) {
  Walk w = paper_b();
  fusion::Engine engine(w.options);
  engine.add_step("a", w.data.steps[0]);
  engine.add_step("b", w.data.steps[0]);
  nav::StepEvent bad = w.data.steps[1];
  bad.t_s = std::numeric_limits<double>::quiet_NaN();
  engine.add_step("b", bad);
  engine.reject("b", fusion::Stream::kEpochs, "malformed epoch: t_s is not finite");
  EXPECT_EQ(engine.wearers(), 2u);
  for (const fusion::Status& s : engine.status()) {
    EXPECT_EQ(s.steps, 1u) << s.device_id;
    EXPECT_EQ(s.steps_rejected, s.device_id == "b" ? 1u : 0u);
    EXPECT_EQ(s.epochs_rejected, s.device_id == "b" ? 1u : 0u);
  }
}

TEST(FusionEngine, WithoutAStartPointAWearerWaitsForAFix) {
  Walk w = paper_b();
  w.options.start.reset();
  fusion::Engine engine(w.options);
  EXPECT_TRUE(engine.add_step("w-000", w.data.steps[0]).empty());
  EXPECT_EQ(engine.status().front().mode, fusion::Mode::kInitializing);
  engine.add_epoch("w-000", w.data.epochs[1]);
  EXPECT_FALSE(engine.add_step("w-000", w.data.steps[2]).empty());
  EXPECT_TRUE(engine.find("w-000")->initialized());
}

TEST(FusionEngine, AMissingInputIsInTheStatusUntilItComesAgain) {
  Walk w = paper_b();
  fusion::Engine engine(w.options);
  const sim::RunData& d = w.data;
  std::size_t j = 0;
  std::size_t k = 0;
  for (; k < 100; ++k) {
    for (; j < d.epochs.size() && d.epochs[j].t_s <= d.steps[k].t_s; ++j) engine.add_epoch("w-000", d.epochs[j]);
    engine.add_step("w-000", d.steps[k]);
  }
  const std::string why = "deadline missed: no step for 2.00 s";
  EXPECT_FALSE(engine.warn_missing("nobody", fusion::Stream::kSteps, why));
  EXPECT_TRUE(engine.warn_missing("w-000", fusion::Stream::kSteps, why));
  // The walker's steps stop, its epochs go on: the filter's own warnings
  // (epochs applied standing) come after, and the status still names the gap.
  for (int n = 0; n < 10 && j < d.epochs.size(); ++n, ++j) engine.add_epoch("w-000", d.epochs[j]);
  EXPECT_EQ(engine.status().front().last_warning, why);
  EXPECT_EQ(engine.status().front().last_warning, why);  // not only in one status
  for (; k < d.steps.size() && d.steps[k].t_s <= d.epochs[j - 1].t_s; ++k) {
  }
  ASSERT_LT(k, d.steps.size());
  engine.add_step("w-000", d.steps[k]);
  EXPECT_NE(engine.status().front().last_warning, why);
}

// The paper's simulations A and B, 100 Monte Carlo runs each, scored against
// the acceptance figures of the navigation core.
#include "wns/sim/report.hpp"
#include "wns/sim/runner.hpp"

#include "scenario_text.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <map>

using namespace wns;

namespace {

const sim::MonteCarloResult& result_of(char which) {
  static std::map<char, sim::MonteCarloResult> cache;
  auto it = cache.find(which);
  if (it == cache.end()) {
    const sim::Scenario s = sim::load_scenario(test::paper_scenario_path(which));
    it = cache.emplace(which, sim::run_monte_carlo(s, sim::default_filters(s), s.runs, s.seed, 2)).first;
  }
  return it->second;
}

const sim::FilterSummary& filter(char which, const std::string& name) {
  for (const sim::FilterSummary& f : result_of(which).filters) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no filter " + name);
}

}  // namespace

TEST(MonteCarlo, TheSameScenarioAndSeedGiveTheSameReportBitForBitWhateverTheThreads) {
  const sim::Scenario s = sim::load_scenario(test::paper_scenario_path('b'));
  const std::string one = sim::report_json(sim::run_monte_carlo(s, sim::default_filters(s), 6, 1234, 1));
  const std::string two = sim::report_json(sim::run_monte_carlo(s, sim::default_filters(s), 6, 1234, 2));
  const std::string other = sim::report_json(sim::run_monte_carlo(s, sim::default_filters(s), 6, 1235, 2));
  EXPECT_EQ(one, two);
  EXPECT_NE(one, other);
}

TEST(MonteCarlo, TheReportFollowsTheWnsSimReportFormat) {
  const nlohmann::json j = nlohmann::json::parse(sim::report_json(result_of('a')));
  EXPECT_EQ(j["format"], "wns-sim-report/1");
  EXPECT_EQ(j["scenario"], "paper-a");
  EXPECT_EQ(j["runs"], 100);
  for (const char* name : {"tightly_coupled", "loosely_coupled", "wns_only"}) {
    const auto& f = j["filters"][name];
    for (const char* key : {"max_mean_horizontal_error_m", "rms_horizontal_error_m", "p95_horizontal_error_m",
                            "final_heading_error_deg_rms", "final_gyro_bias_error_dps_rms", "nees_mean"}) {
      EXPECT_TRUE(f.contains(key)) << name << " lacks " << key;
    }
    EXPECT_EQ(f["per_step"]["mean_horizontal_error_m"].size(), 500u);
    EXPECT_EQ(f["per_step"]["mean_abs_heading_error_deg"].size(), 500u);
  }
  EXPECT_TRUE(j["filters"]["wns_only"]["final_gyro_bias_error_dps_rms"].is_null());
}

TEST(MonteCarlo, WnsAloneDivergesToTensOfMetres) {
  for (char which : {'a', 'b'}) {
    const sim::FilterSummary& f = filter(which, "wns_only");
    EXPECT_GT(f.mean_horizontal_error_m.back(), 20.0) << which;
  }
}

TEST(MonteCarlo, LooselyCoupledGetsNoUpdateWithFewerThanFourSatellitesAndIsWorseInB) {
  const sim::MonteCarloResult& b = result_of('b');
  const sim::FilterSummary& lc = filter('b', "loosely_coupled");
  // Epochs with fewer than 4 satellites (steps 200-500) give the loosely coupled filter nothing.
  const sim::FilterSummary& lc_a = filter('a', "loosely_coupled");
  EXPECT_GT(lc.epochs_without_update, lc_a.epochs_without_update + 100L * b.runs);
  EXPECT_LT(lc.updates, lc_a.updates / 2);
  EXPECT_GT(lc.max_mean_horizontal_error_m, filter('b', "tightly_coupled").max_mean_horizontal_error_m);
  EXPECT_GT(lc.rms_horizontal_error_m, filter('b', "tightly_coupled").rms_horizontal_error_m);
}

TEST(MonteCarlo, ThePapersFilterStaysWithinTwoMetresInA) {
  EXPECT_LE(filter('a', "tightly_coupled").max_mean_horizontal_error_m, 2.0);
}

TEST(MonteCarlo, ThePapersFilterRemovesTheInitialHeadingErrorInA) {
  EXPECT_LE(filter('a', "tightly_coupled").final_heading_error_deg_rms, 1.5);
}

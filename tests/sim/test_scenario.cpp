#include "wns/sim/scenario.hpp"

#include "scenario_text.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

using wns::sim::parse_scenario;
using wns::sim::ScenarioError;

namespace {

nlohmann::json paper_a() { return nlohmann::json::parse(wns::test::read_text(wns::test::paper_scenario_path('a'))); }

// The error message a scenario gives, or "" when it parses.
std::string error_of(const nlohmann::json& j) {
  try {
    parse_scenario(j.dump());
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, BothPaperScenariosParse) {
  const auto a = wns::sim::load_scenario(wns::test::paper_scenario_path('a'));
  EXPECT_EQ(a.name, "paper-a");
  EXPECT_EQ(a.runs, 100);
  EXPECT_EQ(a.total_steps(), 500);
  EXPECT_EQ(a.satellites.size(), 6u);
  const auto b = wns::sim::load_scenario(wns::test::paper_scenario_path('b'));
  EXPECT_EQ(b.legs[3].visible, (std::vector<int>{3, 12}));
  EXPECT_DOUBLE_EQ(b.errors.multipath_correlation_s, 60.0);
}

TEST(Scenario, AnUnknownKeyIsRejectedByName) {
  auto j = paper_a();
  j["errors"]["gyro_bias_sigma_dsp"] = 0.1;
  EXPECT_NE(error_of(j).find("errors.gyro_bias_sigma_dsp"), std::string::npos) << error_of(j);
}

TEST(Scenario, TopLevelExtensionKeysAreAllowed) {
  auto j = paper_a();
  j["x-note"] = "anything";
  EXPECT_EQ(error_of(j), "");
}

TEST(Scenario, AWrongTypeIsRejectedByName) {
  auto j = paper_a();
  j["legs"][1]["heading_deg"] = "ninety";
  const std::string e = error_of(j);
  EXPECT_NE(e.find("legs[1].heading_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("number"), std::string::npos) << e;
}

TEST(Scenario, ANegativeSigmaIsRejectedByName) {
  auto j = paper_a();
  j["errors"]["pseudorange_white_sigma_m"] = -1.0;
  EXPECT_NE(error_of(j).find("errors.pseudorange_white_sigma_m"), std::string::npos) << error_of(j);
}

TEST(Scenario, EmptyLegsAreRejected) {
  auto j = paper_a();
  j["legs"] = nlohmann::json::array();
  EXPECT_NE(error_of(j).find("'legs' must not be empty"), std::string::npos) << error_of(j);
}

TEST(Scenario, AnEmptyGaitIsRejected) {
  auto j = paper_a();
  j["gait"] = nlohmann::json::array();
  EXPECT_NE(error_of(j).find("'gait' must not be empty"), std::string::npos) << error_of(j);
}

TEST(Scenario, AVisiblePrnWithoutASatelliteIsRejected) {
  auto j = paper_a();
  j["legs"][0]["visible"].push_back(31);
  EXPECT_NE(error_of(j).find("legs[0].visible[6]"), std::string::npos) << error_of(j);
}

TEST(Scenario, AMissingFieldAndAWrongFormatAreRejected) {
  auto j = paper_a();
  j["errors"].erase("multipath_sigma_m");
  EXPECT_NE(error_of(j).find("errors.multipath_sigma_m' is missing"), std::string::npos) << error_of(j);
  auto k = paper_a();
  k["format"] = "wns-scenario/2";
  EXPECT_NE(error_of(k).find("format"), std::string::npos);
}

TEST(Scenario, InvalidJsonAndAMissingFileGiveClearErrors) {
  EXPECT_THROW(parse_scenario("{ not json"), ScenarioError);
  try {
    wns::sim::load_scenario("/nonexistent/scenario.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.json"), std::string::npos);
  }
}

// The dashboard's JSON forms of the DDS samples.
#include "channels.hpp"
#include "json_convert.hpp"

#include <gtest/gtest.h>

#include <set>

namespace wd = wns::dashboard;
using nlohmann::json;

namespace {

wns::msg::NavPose sample_pose() {
  wns::msg::NavPose p;
  p.device_id("wearer-001");
  p.gps_week(2238);
  p.t_s(3600.25);
  p.step_index(42);
  p.latitude_deg(36.3741);
  p.longitude_deg(127.3654);
  p.height_m(70.5);
  p.moved_north_m(12.5);
  p.moved_east_m(-3.25);
  p.heading_rad(0.5);
  p.position_covariance_m2({4.0, 1.0, 2.0, 9.0});  // NN, NE, EN, EE (EN differs to expose the index mapping)
  p.satellites_used(5);
  p.satellites_rejected(1);
  p.mode(wns::msg::NAV_DEAD_RECKONING);
  return p;
}

std::set<std::string> schema_properties(const std::string& schema) {
  const json parsed = json::parse(schema);  // kept alive through the loop
  std::set<std::string> names;
  for (const auto& [k, v] : parsed.at("properties").items()) names.insert(k);
  return names;
}

std::set<std::string> keys(const json& j) {
  std::set<std::string> names;
  for (const auto& [k, v] : j.items()) names.insert(k);
  return names;
}

}  // namespace

TEST(DashboardJson, NorthEastCovarianceBecomesTheEastNorthUpBlockWithEastFirst) {
  const auto enu = wd::covariance_ne_to_enu({4.0, 1.0, 2.0, 9.0}, 0.5);
  const std::array<double, 9> expected{9.0, 2.0, 0.0,  //
                                       1.0, 4.0, 0.0,  //
                                       0.0, 0.0, 0.5};
  EXPECT_EQ(enu, expected);
}

TEST(DashboardJson, CovarianceTypeIsDiagonalKnownOnlyWithoutCrossTerms) {
  EXPECT_EQ(wd::covariance_type({4.0, 0.0, 0.0, 9.0}), 2);
  EXPECT_EQ(wd::covariance_type({4.0, 0.1, 0.1, 9.0}), 3);
}

TEST(DashboardJson, GpsWeekAndSecondsMapToUnixUtcWithTheLeapSeconds) {
  // GPS week 2238 began 2022-11-27T00:00:00 GPS = 1669507200 - 18 s UTC.
  const auto t = wd::gps_to_unix(2238, 0.25, 18);
  EXPECT_EQ(t.sec, 1669507182);
  EXPECT_EQ(t.nsec, 250000000u);
  const auto carry = wd::gps_to_unix(2238, 9.9999999999, 18);
  EXPECT_EQ(carry.sec, 1669507182 + 10);
  EXPECT_EQ(carry.nsec, 0u);
}

TEST(DashboardJson, PoseKeepsEveryIdlFieldAndNamesTheMode) {
  const json j = wd::pose_to_json(sample_pose());
  EXPECT_EQ(j.at("device_id"), "wearer-001");
  EXPECT_EQ(j.at("step_index"), 42);
  EXPECT_DOUBLE_EQ(j.at("t_s").get<double>(), 3600.25);
  EXPECT_DOUBLE_EQ(j.at("moved_east_m").get<double>(), -3.25);
  EXPECT_EQ(j.at("position_covariance_m2"), json({4.0, 1.0, 2.0, 9.0}));
  EXPECT_EQ(j.at("satellites_used"), 5);
  EXPECT_EQ(j.at("satellites_rejected"), 1);
  EXPECT_EQ(j.at("mode"), "dead_reckoning");
  EXPECT_EQ(keys(j), schema_properties(wd::pose_schema()));
}

TEST(DashboardJson, PoseAsLocationFixHasPositionEnuCovarianceTimeAndFrame) {
  const json j = wd::pose_to_location_fix(sample_pose(), 18, 0.0);
  EXPECT_DOUBLE_EQ(j.at("latitude").get<double>(), 36.3741);
  EXPECT_DOUBLE_EQ(j.at("longitude").get<double>(), 127.3654);
  EXPECT_DOUBLE_EQ(j.at("altitude").get<double>(), 70.5);
  EXPECT_EQ(j.at("frame_id"), "wearer-001");
  EXPECT_EQ(j.at("timestamp").at("sec"), 1669507182 + 3600);
  EXPECT_EQ(j.at("timestamp").at("nsec"), 250000000);
  EXPECT_EQ(j.at("position_covariance"), json({9.0, 2.0, 0.0, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(j.at("position_covariance_type"), 3);
  EXPECT_EQ(keys(j), schema_properties(wd::location_fix_schema()));
  EXPECT_EQ(json::parse(wd::location_fix_schema()).at("title"), "foxglove.LocationFix");
}

TEST(DashboardJson, StatusAndGnssSummaryMatchTheirSchemas) {
  wns::msg::FusionStatus s;
  s.device_id("wearer-002");
  s.mode(wns::msg::NAV_TIGHTLY_COUPLED);
  s.nis_mean_per_dof(0.93);
  s.epochs_rejected(3);
  s.last_warning("epoch out of order");
  const json js = wd::status_to_json(s);
  EXPECT_EQ(js.at("mode"), "tightly_coupled");
  EXPECT_EQ(js.at("epochs_rejected"), 3);
  EXPECT_EQ(js.at("last_warning"), "epoch out of order");
  EXPECT_EQ(keys(js), schema_properties(wd::status_schema()));

  wns::msg::GnssEpoch e;
  e.device_id("wearer-002");
  wns::msg::SatelliteObservation sat;
  sat.system('G');
  sat.prn(5);
  sat.cn0_dbhz(42.0);
  e.satellites().push_back(sat);
  sat.system('E');
  sat.prn(14);
  e.satellites().push_back(sat);
  const json jg = wd::gnss_epoch_to_json(e);
  ASSERT_EQ(jg.at("satellites").size(), 2u);
  EXPECT_EQ(jg.at("satellites")[0].at("id"), "G05");
  EXPECT_EQ(jg.at("satellites")[1].at("id"), "E14");
  EXPECT_EQ(keys(jg), schema_properties(wd::gnss_epoch_schema()));
  EXPECT_EQ(keys(wd::step_to_json(wns::msg::StepEvent{})), schema_properties(wd::step_schema()));
}

TEST(DashboardJson, ChannelsAdvertiseThePosesTwiceOnceAsLocationFix) {
  const auto channels = wd::dashboard_channels(true, true);
  std::set<std::uint32_t> ids;
  int fixes = 0;
  for (const auto& c : channels) {
    ids.insert(c.id);
    EXPECT_EQ(c.encoding, "json");
    EXPECT_EQ(c.schema_encoding, "jsonschema");
    EXPECT_TRUE(json::parse(c.schema).is_object()) << c.topic;
    if (c.schema_name == "foxglove.LocationFix") ++fixes;
  }
  EXPECT_EQ(ids.size(), channels.size());
  EXPECT_EQ(fixes, 1);
  // Poses, fixes, status, the track history and the smoothed tracks stay without the step and epoch channels.
  EXPECT_EQ(wd::dashboard_channels(false, false).size(), 5u);
}

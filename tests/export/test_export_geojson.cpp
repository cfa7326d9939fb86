// Our GeoJSON parsed back with nlohmann-json and checked against RFC 7946:
// a FeatureCollection of Features, each with a geometry and a properties
// object, positions [longitude, latitude, height] (3.1.1) holding the poses'
// values, a LineString of two or more positions (3.1.4), no "crs" (4).
#include "sample_tracks.hpp"

#include "wns/export/writers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

namespace wns::exports {
namespace {

using nlohmann::json;

json exported(const std::vector<Track>& tracks) {
  std::ostringstream out;
  write_geojson(out, tracks);
  return json::parse(out.str());
}

TEST(GeoJsonRfc7946, IsAFeatureCollectionOfLineStringsInLonLatOrder) {
  // Longitudes far from latitudes (and of the other sign), so that a swap cannot pass.
  const std::vector<Track> tracks = {testing::walk("a", 25, 36.5, 127.25, 30.0, 2200, 10.0),
                                     testing::walk("b", 12, -33.45, -70.66, 20.0, 2200, 20.0)};
  const json j = exported(tracks);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("type"), "FeatureCollection");
  EXPECT_FALSE(j.contains("crs"));
  ASSERT_TRUE(j.at("features").is_array());
  ASSERT_EQ(j.at("features").size(), tracks.size());
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const json& f = j.at("features")[k];
    EXPECT_EQ(f.at("type"), "Feature");
    ASSERT_TRUE(f.at("properties").is_object());
    const json& g = f.at("geometry");
    EXPECT_EQ(g.at("type"), "LineString");
    const json& c = g.at("coordinates");
    ASSERT_TRUE(c.is_array());
    ASSERT_GE(c.size(), 2U);
    ASSERT_EQ(c.size(), tracks[k].points.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      ASSERT_EQ(c[i].size(), 3U);
      const double lon = c[i][0].get<double>();
      const double lat = c[i][1].get<double>();
      EXPECT_GE(lon, -180.0);
      EXPECT_LE(lon, 180.0);
      EXPECT_GE(lat, -90.0);
      EXPECT_LE(lat, 90.0);
      EXPECT_NEAR(lon, tracks[k].points[i].longitude_deg, 5e-10);
      EXPECT_NEAR(lat, tracks[k].points[i].latitude_deg, 5e-10);
      EXPECT_NEAR(c[i][2].get<double>(), tracks[k].points[i].height_m, 5e-4);
    }
    const json& p = f.at("properties");
    EXPECT_EQ(p.at("device_id"), tracks[k].device_id);
    EXPECT_EQ(p.at("poses"), tracks[k].points.size());
    const ModeCounts m = count_modes(tracks[k]);
    EXPECT_EQ(p.at("modes").at("tightly_coupled"), m.tightly_coupled);
    EXPECT_EQ(p.at("modes").at("dead_reckoning"), m.dead_reckoning);
    EXPECT_EQ(p.at("modes").at("initializing"), m.initializing);
    for (const char* parallel :
         {"times", "steps", "point_modes", "sigma_north_m", "sigma_east_m", "cov_north_east_m2"}) {
      ASSERT_EQ(p.at(parallel).size(), c.size()) << parallel;
    }
    for (std::size_t i = 0; i < c.size(); ++i) {
      EXPECT_NEAR(p.at("sigma_north_m")[i].get<double>(), tracks[k].points[i].sigma_north_m(), 5e-5);
      EXPECT_NEAR(p.at("sigma_east_m")[i].get<double>(), tracks[k].points[i].sigma_east_m(), 5e-5);
    }
  }
}

TEST(GeoJsonRfc7946, ASinglePoseIsAPointNotAOnePositionLineString) {
  const json j = exported({testing::walk("solo", 1, 36.5, 127.25, 1.0, 2200, 10.0)});
  const json& g = j.at("features").at(0).at("geometry");
  EXPECT_EQ(g.at("type"), "Point");
  ASSERT_EQ(g.at("coordinates").size(), 3U);
  EXPECT_GT(g.at("coordinates")[0].get<double>(), 100.0);  // the longitude first
}

TEST(GeoJsonRfc7946, NoTracksIsAnEmptyFeatureCollection) {
  const json j = exported({});
  EXPECT_EQ(j.at("type"), "FeatureCollection");
  EXPECT_TRUE(j.at("features").is_array());
  EXPECT_TRUE(j.at("features").empty());
}

}  // namespace
}  // namespace wns::exports

#include "data_files.hpp"

#include <wns/gnss/spp_fde.hpp>

#include <gtest/gtest.h>

namespace wns::gnss {
namespace {

using test::real_data;

struct GeonetEpoch {
  ObsFile obs = read_rinex_obs(real_data(test::kGeonetObs));
  NavFile nav = read_rinex_nav(real_data(test::kGeonetNav));
  CandidateSet candidates = build_candidates(obs.epochs.at(0), nav.ephemerides, MeasurementOptions());
};

double error_m(const SppFdeResult& r, const ObsFile& obs) {
  return (r.r_ecef_m - obs.header.approx_position_ecef_m).norm();
}

}  // namespace

TEST(SppFde, AConsistentEpochPassesTheChiSquareTestWithoutExclusions) {
  const GeonetEpoch g;
  ASSERT_EQ(g.candidates.satellites.size(), 8u);
  const SppFdeResult r = solve_spp_fde(g.candidates, g.nav.klobuchar_gps, Eigen::Vector3d::Zero(), SppFdeOptions());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.chi2_passed);
  EXPECT_EQ(r.clock_systems, "G");
  EXPECT_LT(error_m(r, g.obs), 3.0);
  for (const SatelliteResidual& s : r.residuals) EXPECT_NE(s.status, "excluded by FDE");
  // The epoch for the filter carries the used satellites with their modelled atmosphere.
  EXPECT_EQ(static_cast<int>(r.epoch.satellites.size()), r.satellites_used);
  for (const auto& s : r.epoch.satellites) {
    EXPECT_GT(s.extra_delay_m, 2.0);  // troposphere alone is over 2.3 m
    EXPECT_GE(s.elevation_rad, 10.0 * 3.14159265358979323846 / 180.0);
  }
}

TEST(SppFde, AFiftyMetreFaultIsDetectedAndItsSatelliteExcluded) {
  GeonetEpoch g;
  // The satellite with the highest elevation (G20 at this epoch) has the least redundancy to hide a fault.
  g.candidates.satellites[3].pseudorange_m += 50.0;
  const SppFdeResult r = solve_spp_fde(g.candidates, g.nav.klobuchar_gps, Eigen::Vector3d::Zero(), SppFdeOptions());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.chi2_passed);
  EXPECT_EQ(r.residuals[3].status, "excluded by FDE");
  EXPECT_LT(error_m(r, g.obs), 3.0);
  // Without FDE the fault goes into the position.
  SppFdeOptions no_fde;
  no_fde.max_exclusions = 0;
  const SppFdeResult bad = solve_spp_fde(g.candidates, g.nav.klobuchar_gps, Eigen::Vector3d::Zero(), no_fde);
  ASSERT_TRUE(bad.ok);
  EXPECT_FALSE(bad.chi2_passed);
  EXPECT_GT(error_m(bad, g.obs), 5.0);
}

TEST(SppFde, TooFewSatellitesGiveNoSolutionAndSayWhy) {
  GeonetEpoch g;
  g.candidates.satellites.resize(3);
  const SppFdeResult r = solve_spp_fde(g.candidates, g.nav.klobuchar_gps, Eigen::Vector3d::Zero(), SppFdeOptions());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("too few satellites"), std::string::npos);
}

TEST(SppFde, GpsAndGalileoEachGetTheirOwnReceiverClock) {
  const ObsFile obs = read_rinex_obs(real_data(test::kNagoyaObs));
  const NavFile nav = read_rinex_nav(real_data(test::kNagoyaNav));
  MeasurementOptions m;
  m.systems = "GE";
  const CandidateSet cs = build_candidates(obs.epochs.at(0), nav.ephemerides, m);
  const SppFdeResult r = solve_spp_fde(cs, nav.klobuchar_gps, obs.header.approx_position_ecef_m, SppFdeOptions());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.clock_bias_m.size(), 2);
  EXPECT_TRUE(r.clock_systems == "GE" || r.clock_systems == "EG");
  // The Galileo-GPS receiver bias is metres to tens of metres, not kilometres.
  EXPECT_LT(std::abs(r.clock_bias_m(0) - r.clock_bias_m(1)), 100.0);
}

}  // namespace wns::gnss

#include "data_files.hpp"

#include <wns/gnss/ephemeris.hpp>
#include <wns/gnss/rinex_nav.hpp>
#include <wns/gnss/sp3.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace wns::gnss {

using test::real_data;

// Broadcast (antenna phase centre) against CODE's final orbit (centre of
// mass), every GPS satellite at every SP3 epoch (5 min) where a healthy
// ephemeris with |t - toe| <= 2 h exists. No phase-centre offset is applied
// to the SP3 positions, so the figure includes the 0.7-1.6 m radial offset
// between the two reference points; the second figure removes each
// satellite's mean radial difference (an estimate of that offset) to show
// the orbit error itself.
TEST(BroadcastEphemeris, GpsOrbitsAgreeWithThePreciseOrbitWithinTwoMetres) {
  const NavFile nav = read_rinex_nav(real_data(test::kBrdc));
  const Sp3File sp3 = read_sp3(real_data(test::kSp3));
  ASSERT_TRUE(nav.errors.empty());
  ASSERT_TRUE(sp3.errors.empty());
  ASSERT_EQ(sp3.time_system, "GPS");
  struct Sum {
    double d2 = 0.0;
    double radial = 0.0;
    double radial2 = 0.0;
    int n = 0;
  };
  std::map<int, Sum> per_sat;
  double d2 = 0.0;
  int n = 0;
  for (const Sp3Record& r : sp3.records) {
    if (r.system != 'G') continue;
    const Ephemeris* e = select_ephemeris(nav.ephemerides, 'G', r.prn, r.time);
    if (!e) continue;
    const Eigen::Vector3d d = satellite_state(*e, r.time).r_ecef_m - r.r_ecef_m;
    const double radial = d.dot(r.r_ecef_m.normalized());
    d2 += d.squaredNorm();
    ++n;
    Sum& s = per_sat[r.prn];
    s.d2 += d.squaredNorm();
    s.radial += radial;
    s.radial2 += radial * radial;
    ++s.n;
  }
  ASSERT_GT(n, 2000);
  ASSERT_EQ(per_sat.size(), 31u);
  const double rms_m = std::sqrt(d2 / n);
  double d2_offset_removed = 0.0;
  for (const auto& [prn, s] : per_sat) d2_offset_removed += s.d2 - s.radial * s.radial / s.n;
  const double rms_offset_removed_m = std::sqrt(d2_offset_removed / n);
  std::printf("broadcast vs SP3: 3D RMS %.3f m over %d satellite-epochs (%zu satellites); %.3f m with each "
              "satellite's mean radial offset removed\n",
              rms_m, n, per_sat.size(), rms_offset_removed_m);
  EXPECT_LE(rms_m, 2.0);
  EXPECT_LT(rms_offset_removed_m, rms_m);
}

// Found by fuzz_sp3: an epoch second "nan" (or a month 13) reached the week
// arithmetic (undefined behaviour); "nan" coordinates were kept as positions.
TEST(Sp3, AnEpochThatIsNotADateOrACoordinateThatIsNotANumberIsReportedAndDropped) {
  const std::string header = "#dP2021  4 28  0  0  0.00000000     289 d+D   IGb14 FIT AIUB\n";
  const std::string record = "PG01  13287.682546 -15491.926575  16545.690647    703.963460\n";
  for (const char* epoch : {"*  2021  4 28 18  0        nan\n", "*  2021 13 28 18  0  0.00000000\n"}) {
    std::istringstream in(header + epoch + record + "EOF\n");
    const Sp3File f = parse_sp3(in, "test.sp3");
    EXPECT_TRUE(f.records.empty()) << epoch;
    ASSERT_EQ(f.errors.size(), 1u) << epoch;
    EXPECT_EQ(f.errors[0].line, 2);
    EXPECT_NE(f.errors[0].message.find("bad epoch line"), std::string::npos);
  }
  std::istringstream in(header + "*  2021  4 28 18  0  0.00000000\n" +
                        "PG01  13287.682546           nan  16545.690647    703.963460\n" + record + "EOF\n");
  const Sp3File f = parse_sp3(in, "test.sp3");
  ASSERT_EQ(f.records.size(), 1u);
  EXPECT_NEAR(f.records[0].r_ecef_m.x(), 13287682.546, 1e-3);
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].line, 3);
  EXPECT_NE(f.errors[0].message.find("bad position record"), std::string::npos);
}

// Found by fuzz_sp3: a coordinate of 1e307 km became an infinite position in metres. A position over 10^6 km
// from the Earth's centre (no navigation satellite is beyond 50 000 km) is reported and dropped.
TEST(Sp3, APositionThatIsNoOrbitIsReportedAndDropped) {
  const std::string header = "#dP2021  4 28  0  0  0.00000000     289 d+D   IGb14 FIT AIUB\n";
  const std::string record = "PG01  13287.682546 -15491.926575  16545.690647    703.963460\n";
  std::istringstream in(header + "*  2021  4 28 18  0  0.00000000\n" +
                        "PG02  13287.682546      -1.5e307  16545.690647    703.963460\n" +
                        "PG03   2000000.000 -15491.926575  16545.690647    703.963460\n" + record + "EOF\n");
  const Sp3File f = parse_sp3(in, "test.sp3");
  ASSERT_EQ(f.records.size(), 1u);
  EXPECT_EQ(f.records[0].prn, 1);
  ASSERT_EQ(f.errors.size(), 2u);
  EXPECT_EQ(f.errors[0].line, 3);
  EXPECT_EQ(f.errors[1].line, 4);
  EXPECT_NE(f.errors[0].message.find("not that of a satellite"), std::string::npos) << f.errors[0].message;
}

TEST(BroadcastEphemeris, VelocityIsTheDerivativeOfPosition) {
  const NavFile nav = read_rinex_nav(real_data(test::kGeonetNav));
  const Ephemeris& e = nav.ephemerides.front();
  const SatelliteState s0 = satellite_state(e, e.toe);
  const SatelliteState s1 = satellite_state(e, add_seconds(e.toe, 1.0));
  const Eigen::Vector3d mid = 0.5 * (s0.v_ecef_mps + s1.v_ecef_mps);
  EXPECT_LT((mid - (s1.r_ecef_m - s0.r_ecef_m)).norm(), 1e-3);
  // GPS orbit: radius about 26,560 km, ECEF speed about 3.9 km/s or less.
  EXPECT_NEAR(s0.r_ecef_m.norm(), 26.56e6, 0.2e6);
  EXPECT_LT(s0.v_ecef_mps.norm(), 4.1e3);
}

// The analytic velocity against the central difference of the positions 1 s either side (its truncation
// error, the third derivative over 6, is about 1e-5 m/s for these orbits), for every record of a
// four-system navigation file, BeiDou GEO (its own rotation) included, and for a record with CNAV's A dot
// and Delta n dot.
TEST(BroadcastEphemeris, AnalyticVelocityIsTheDerivativeOfThePositionForEverySystemAndOrbit) {
  const NavFile nav = read_rinex_nav(real_data(test::kNagoyaNav));
  const auto difference = [](const Ephemeris& e) {
    const GpsTime t = add_seconds(e.toe, 600.0);
    const Eigen::Vector3d numeric =
        (satellite_state(e, add_seconds(t, 1.0)).r_ecef_m - satellite_state(e, add_seconds(t, -1.0)).r_ecef_m) / 2.0;
    return (satellite_state(e, t).v_ecef_mps - numeric).norm();
  };
  std::map<char, int> tested;
  int geo = 0;
  for (const Ephemeris& e : nav.ephemerides) {
    EXPECT_LT(difference(e), 1e-4) << e.system << e.prn;
    ++tested[e.system];
    if (e.system == 'C' && (e.prn <= 5 || (e.prn >= 59 && e.prn <= 63))) ++geo;
  }
  for (const char system : {'G', 'E', 'C', 'J'}) EXPECT_GT(tested[system], 0) << system;
  EXPECT_GT(geo, 0);
  Ephemeris cnav = nav.ephemerides.front();
  cnav.a_dot_mps = 0.02;
  cnav.delta_n_dot_radps2 = 2e-13;
  EXPECT_LT(difference(cnav), 1e-4);
}

TEST(BroadcastEphemeris, ClockHasTheRelativisticTermOfTheOrbit) {
  const NavFile nav = read_rinex_nav(real_data(test::kGeonetNav));
  const Ephemeris& e = nav.ephemerides.front();
  // |F e sqrt(A)| bounds the periodic term: 4.4428e-10 * 0.00596 * 5153.6 = 13.6 ns.
  double max_abs = 0.0;
  for (int k = 0; k < 12; ++k) {
    max_abs = std::max(max_abs, std::abs(satellite_state(e, add_seconds(e.toe, 1000.0 * k)).relativistic_s));
  }
  EXPECT_LE(max_abs, 4.442807633e-10 * e.e * e.sqrt_a_sqrtm + 1e-15);
  EXPECT_GT(max_abs, 0.5 * 4.442807633e-10 * e.e * e.sqrt_a_sqrtm);
}

TEST(BroadcastEphemeris, TransmissionTimeSatisfiesThePseudorangeEquation) {
  const NavFile nav = read_rinex_nav(real_data(test::kGeonetNav));
  const Ephemeris& e = nav.ephemerides.front();
  const GpsTime t_rx = add_seconds(e.toe, 600.0);
  const double p_m = 2.2e7;
  GpsTime t_tx;
  const SatelliteState s = state_at_transmission(e, t_rx, p_m, &t_tx);
  // t_tx = t_rx - P / c - dt_sv(t_tx), to 0.1 ns (3 cm; a time of week near 5e5 s holds ~1e-10 s in a double).
  EXPECT_NEAR(seconds_between(t_rx, t_tx), p_m / 299792458.0 + s.clock_s, 1e-10);
}

TEST(EphemerisSelection, TheNearestHealthyToeWithinTwoHoursIsChosen) {
  const NavFile nav = read_rinex_nav(real_data(test::kGeonetNav));
  const GpsTime t = gps_time_from_calendar({2005, 4, 2, 0, 30, 0.0});
  const Ephemeris* e = select_ephemeris(nav.ephemerides, 'G', 3, t);
  ASSERT_NE(e, nullptr);
  EXPECT_DOUBLE_EQ(e->toe_sow_s, 518400.0);  // 00:00 rather than 02:00
  std::vector<Ephemeris> unhealthy = {*e};
  unhealthy[0].health = 1;
  EXPECT_EQ(select_ephemeris(unhealthy, 'G', 3, t), nullptr);
  EXPECT_EQ(select_ephemeris(nav.ephemerides, 'G', 3, add_seconds(t, 3.0 * 86400.0)), nullptr);  // no toe within 2 h
}

}  // namespace wns::gnss

// The signal table against the u-blox F9 interface description (1.5.4,
// signal identifiers) and RINEX 3.05 Table 4-6, and the per-signal group
// delays against IS-GPS-200 20.3.3.3.3.2 and the Galileo OS SIS ICD 5.1.5.
#include <wns/gnss/group_delay.hpp>
#include <wns/gnss/signals.hpp>
#include <wns/gnss/ubx.hpp>

#include <gtest/gtest.h>

namespace wns::gnss {

TEST(Signals, UbloxSignalIdentifiersMapToTheirRinexCodes) {
  EXPECT_EQ(rawx_signal_code('G', 0), "1C");
  EXPECT_EQ(rawx_signal_code('G', 3), "2L");
  EXPECT_EQ(rawx_signal_code('G', 7), "5Q");
  EXPECT_EQ(rawx_signal_code('E', 4), "5Q");
  EXPECT_EQ(rawx_signal_code('E', 9), "6C");
  EXPECT_EQ(rawx_signal_code('C', 10), "6I");  // B3I D2
  EXPECT_EQ(rawx_signal_code('C', 5), "1P");   // B1C pilot
  EXPECT_EQ(rawx_signal_code('C', 8), "5D");   // B2a data
  EXPECT_EQ(rawx_signal_code('J', 1), "1Z");   // L1S
  EXPECT_EQ(rawx_signal_code('G', 1), "");     // not defined
  ASSERT_NE(ubx_signal(3, 4), nullptr);
  EXPECT_EQ(ubx_signal(3, 4)->band, Band::kBdsB3I);
}

TEST(Signals, ObservationCodesOfBothRinexVersionsAreParsed) {
  EXPECT_EQ(parse_obs_code('G', "C2W").band, Band::kGpsL2);
  EXPECT_EQ(parse_obs_code('G', "C2W").kind, ObsCode::Kind::kSignal);
  EXPECT_EQ(parse_obs_code('G', "P2").attribute, 'W');
  EXPECT_EQ(parse_obs_code('G', "C1").attribute, 'C');
  EXPECT_EQ(parse_obs_code('C', "C2I").band, Band::kBdsB1I);
  EXPECT_EQ(parse_obs_code('C', "C1I").band, Band::kBdsB1I);  // RINEX 3.02
  EXPECT_EQ(parse_obs_code('C', "C1P").band, Band::kBdsB1C);
  EXPECT_EQ(parse_obs_code('E', "C7Q").band, Band::kGalE5b);
  EXPECT_EQ(parse_obs_code('G', "X1 ").kind, ObsCode::Kind::kOther);
  EXPECT_EQ(parse_obs_code('G', "C1Q").kind, ObsCode::Kind::kInvalid);  // no Q on GPS L1
  EXPECT_EQ(parse_obs_code('G', "C9C").kind, ObsCode::Kind::kInvalid);
}

TEST(Signals, EveryBandIsInTheTableOnce) {
  for (const BandInfo& b : all_bands()) EXPECT_EQ(&band_info(b.band), &b);
}

TEST(GroupDelay, GpsL2PTakesGammaTimesTgdAndL1TakesTgd) {
  Ephemeris e;
  e.system = 'G';
  e.tgd_s = -1.0e-8;
  const double gamma = (1575.42 / 1227.60) * (1575.42 / 1227.60);
  EXPECT_DOUBLE_EQ(signal_group_delay_s(e, Band::kGpsL1, 'C'), -1.0e-8);
  EXPECT_NEAR(signal_group_delay_s(e, Band::kGpsL2, 'W'), gamma * -1.0e-8, 1e-20);
  e.message = NavMessage::kGpsCnav;
  e.isc_s[kIscL2C] = 2.0e-9;
  EXPECT_NEAR(signal_group_delay_s(e, Band::kGpsL2, 'L'), -1.2e-8, 1e-20);  // TGD - ISC_L2C
}

TEST(GroupDelay, GalileoE5aWithTheInavClockCarriesBothBgds) {
  Ephemeris e;
  e.system = 'E';
  e.data_sources = 0x5;  // I/NAV
  e.tgd_s = 2.0e-9;      // BGD(E1, E5a)
  e.tgd2_s = 3.0e-9;     // BGD(E1, E5b)
  const double ga = (1575.42 / 1176.45) * (1575.42 / 1176.45);
  const double gb = (1575.42 / 1207.14) * (1575.42 / 1207.14);
  EXPECT_DOUBLE_EQ(signal_group_delay_s(e, Band::kGalE1, 'C'), 3.0e-9);
  EXPECT_NEAR(signal_group_delay_s(e, Band::kGalE5b, 'Q'), gb * 3.0e-9, 1e-20);
  EXPECT_NEAR(signal_group_delay_s(e, Band::kGalE5a, 'Q'), 3.0e-9 + (ga - 1.0) * 2.0e-9, 1e-20);
}

// Which signals carry their own broadcast group delay: the others get the
// inter-signal bias sigma in the single point (spp_fde.hpp).
TEST(GroupDelay, OnlySignalsWithTheirOwnBroadcastDelayAreMarkedBroadcast) {
  Ephemeris gps;
  gps.system = 'G';
  EXPECT_TRUE(group_delay_broadcast(gps, Band::kGpsL1, 'W'));  // P(Y): TGD is its delay
  EXPECT_TRUE(group_delay_broadcast(gps, Band::kGpsL2, 'W'));
  EXPECT_FALSE(group_delay_broadcast(gps, Band::kGpsL1, 'C'));  // C/A: P1-C1 not in LNAV
  EXPECT_FALSE(group_delay_broadcast(gps, Band::kGpsL5, 'Q'));
  gps.message = NavMessage::kGpsCnav;
  EXPECT_TRUE(group_delay_broadcast(gps, Band::kGpsL1, 'C'));
  EXPECT_TRUE(group_delay_broadcast(gps, Band::kGpsL5, 'Q'));
  Ephemeris gal;
  gal.system = 'E';
  EXPECT_TRUE(group_delay_broadcast(gal, Band::kGalE5a, 'Q'));
  EXPECT_FALSE(group_delay_broadcast(gal, Band::kGalE6, 'C'));
  Ephemeris bds;
  bds.system = 'C';
  EXPECT_TRUE(group_delay_broadcast(bds, Band::kBdsB3I, 'I'));
  EXPECT_FALSE(group_delay_broadcast(bds, Band::kBdsB1C, 'P'));
  bds.message = NavMessage::kBdsCnav1;
  EXPECT_TRUE(group_delay_broadcast(bds, Band::kBdsB1C, 'P'));
}

TEST(Signals, SystemListsGiveTheirLettersOrSayWhatIsWrong) {
  std::string error;
  EXPECT_EQ(system_letters("G,E,C", "GEC", error).value_or("?"), "GEC");
  EXPECT_EQ(system_letters("GE", "GECJ", error).value_or("?"), "GE");
  EXPECT_FALSE(system_letters("G,J", "GEC", error));
  EXPECT_EQ(error, "unsupported system 'J' (G, E, C)");
  EXPECT_FALSE(system_letters(",", "GEC", error));
  EXPECT_EQ(error, "empty");
}

}  // namespace wns::gnss

// GPS LNAV from u-blox RXM-SFRBX: parity known answers and failures, and the
// ephemerides of the Longmont log (G10, G23, G27, G32 complete, stated).
#include "data_files.hpp"

#include <wns/gnss/lnav.hpp>
#include <wns/gnss/spp_run.hpp>
#include <wns/gnss/ubx_nav.hpp>

#include <gtest/gtest.h>

#include <set>

namespace wns::gnss {
namespace {

const char* kLongmontUbx = "walk-longmont-2025/gnss_1730.ubx";

std::vector<SfrbxMessage> gps_subframes(const UbxStream& s) {
  std::vector<SfrbxMessage> out;
  for (const UbxFrame& f : s.frames) {
    SfrbxMessage m;
    std::string err;
    if (f.msg_class == 0x02 && f.msg_id == 0x13 && decode_sfrbx(f, m, err) && m.system == 'G' && m.signal_id == 0)
      out.push_back(m);
  }
  return out;
}

TEST(Lnav, ParityOfAnAllZeroWordWithZeroStarBitsIsZero) {
  EXPECT_EQ(lnav_parity_bits(0u, 0, 0), 0u);
  EXPECT_TRUE(lnav_word_parity_ok(0u, 0, 0));
  // D30* = 1 inverts the data: zero transmitted bits are all-one source bits,
  // whose parity equations (14, 14, 14, 14, 15, 13 bits) give 0 0 0 0 1 1, each then XOR its star bit
  // (D29* = 0 for D25, D27, D30; D30* = 1 for D26, D28, D29): 0 1 0 1 0 1.
  EXPECT_EQ(lnav_parity_bits(0u, 0, 1), 0b010101u);
}

TEST(Lnav, EveryWordOfTheLongmontSubframesPassesParityAndEverySingleBitFlipIsCaught) {
  const UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const std::vector<SfrbxMessage> sfs = gps_subframes(s);
  ASSERT_EQ(sfs.size(), 80u);
  int words = 0;
  for (const SfrbxMessage& m : sfs) {
    for (std::uint32_t w : m.words) {
      const std::uint32_t w30 = w & 0x3FFFFFFFu;
      const int d29 = static_cast<int>(w >> 31), d30 = static_cast<int>((w >> 30) & 1u);
      ASSERT_TRUE(lnav_word_parity_ok(w30, d29, d30));
      for (int b = 0; b < 30; ++b) EXPECT_FALSE(lnav_word_parity_ok(w30 ^ (1u << b), d29, d30)) << "bit " << b;
      ++words;
    }
  }
  EXPECT_EQ(words, 800);
}

TEST(Lnav, AFlippedBitRejectsTheSubframeNamingTheWordAndIsCounted) {
  UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const UbxLog good = decode_ubx_log(s, "longmont");
  EXPECT_EQ(good.counters.gps_parity_failures, 0);
  for (UbxFrame& f : s.frames) {
    if (f.msg_class == 0x02 && f.msg_id == 0x13 && f.payload[0] == 0 && f.payload[2] == 0) {
      f.payload[8 + 4 * 4 + 1] ^= 0x10;  // word 5, a data bit
      break;
    }
  }
  const UbxLog bad = decode_ubx_log(s, "longmont");
  EXPECT_EQ(bad.counters.gps_parity_failures, 1);
  EXPECT_EQ(bad.counters.gps_lnav_subframes, good.counters.gps_lnav_subframes - 1);
  bool named = false;
  for (const ParseError& e : bad.errors) named = named || e.message.find("parity fails in word 5") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(Lnav, TheLongmontLogGivesTheFourStatedEphemeridesWithMatchingIssues) {
  const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  std::set<int> prns;
  for (const Ephemeris& e : log.ephemerides) {
    if (e.message != NavMessage::kGpsLnav) continue;  // Galileo I/NAV: test_inav.cpp; CNAV: test_nav_messages.cpp
    prns.insert(e.prn);
    EXPECT_EQ(e.toe.week, 2381);              // 2025-08-28
    EXPECT_DOUBLE_EQ(e.toe_sow_s, 410400.0);  // Thursday 18:00, within 2 h of the 17:30 log
    EXPECT_EQ(static_cast<int>(e.iodc) & 0xFF, static_cast<int>(e.iode));
    EXPECT_EQ(e.health, 0);
    EXPECT_NEAR(e.sqrt_a_sqrtm, 5153.6, 0.2);  // GPS semi-major axis 26 560 km
    EXPECT_LT(e.e, 0.03);
    EXPECT_NEAR(e.i0_rad, 55.0 * 3.14159265 / 180.0, 0.05);
    const SatelliteState st = satellite_state(e, e.toe);
    EXPECT_NEAR(st.r_ecef_m.norm(), 26.56e6, 0.4e6);
    EXPECT_NEAR(st.v_ecef_mps.norm(), 3.0e3, 0.9e3);
  }
  EXPECT_EQ(prns, (std::set<int>{10, 23, 27, 32}));
  EXPECT_EQ(log.counters.gps_iode_mismatches, 0);
  // No subframe 4 page 18 in the 2 min log; CNAV message type 30 carries the same parameters.
  EXPECT_TRUE(log.klobuchar_gps.valid);
  EXPECT_GT(log.klobuchar_gps.alpha[0], 0.0);
  EXPECT_GT(log.klobuchar_gps.beta[0], 0.0);
}

TEST(Lnav, SinglePointWithTheDecodedEphemeridesLandsNearTheReceiversOwnSolution) {
  const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  ASSERT_FALSE(log.pvt.empty());
  const SppRunSummary s = run_spp(obs_file_from_ubx(log), nav_file_from_ubx(log), SppRunOptions());
  ASSERT_GT(s.solved, 500);
  const NavPvt& p = log.pvt.front();
  const Eigen::Vector3d ref = wns::nav::ecef_from_geodetic(
      wns::nav::Geodetic{p.lat_deg * wns::nav::kDegToRad, p.lon_deg * wns::nav::kDegToRad, p.height_m});
  // Four satellites, no ionosphere parameters: metres, not kilometres (a wrong
  // scale factor or week would put it far off). Measured 8.3 m horizontal RMS (RTKLIB 8.5 m).
  EXPECT_LT((s.solutions.front().result.r_ecef_m - ref).norm(), 25.0);
}

}  // namespace
}  // namespace wns::gnss

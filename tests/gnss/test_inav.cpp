// Galileo I/NAV from u-blox RXM-SFRBX: CRC-24Q known answers, a real page of
// the Longmont log decoded field by field, corrupted pages rejected and
// counted, and the decoded ephemerides against an independent decoder
// (convbin of RTKLIB demo5, tests/gnss/data/longmont_gal_inav_convbin.rnx).
#include "data_files.hpp"

#include <wns/gnss/inav.hpp>
#include <wns/gnss/pos_reader.hpp>
#include <wns/gnss/rinex_nav.hpp>
#include <wns/gnss/spp_run.hpp>
#include <wns/gnss/ubx_nav.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace wns::gnss {
namespace {

const char* kLongmontUbx = "walk-longmont-2025/gnss_1730.ubx";
// Byte offsets of E1-B pages of E29 in gnss_1730.ubx (found by scanning the SFRBX frames).
constexpr long kE29Word1Offset = 163305;
constexpr long kE29Word5Offset = 208060;

std::string convbin_excerpt() { return std::string(WNS_GNSS_TEST_DATA_DIR) + "/longmont_gal_inav_convbin.rnx"; }

std::vector<std::uint8_t> bits_of(const std::string& text) {
  std::vector<std::uint8_t> out;
  for (unsigned char c : text)
    for (int k = 7; k >= 0; --k) out.push_back(static_cast<std::uint8_t>((c >> k) & 1));
  return out;
}

SfrbxMessage page_at(const UbxStream& s, long offset) {
  for (const UbxFrame& f : s.frames) {
    if (f.offset != offset) continue;
    SfrbxMessage m;
    std::string err;
    EXPECT_TRUE(decode_sfrbx(f, m, err)) << err;
    return m;
  }
  ADD_FAILURE() << "no frame at byte " << offset;
  return SfrbxMessage();
}

UbxFrame* frame_at(UbxStream& s, long offset) {
  for (UbxFrame& f : s.frames)
    if (f.offset == offset) return &f;
  return nullptr;
}

TEST(Inav, Crc24qGivesTheCatalogueCheckValueAndThePolynomialForOneBit) {
  // CRC-24Q = CRC-24/LTE-A in the CRC catalogue: check value over ASCII "123456789" is 0xCDE703.
  EXPECT_EQ(crc24q(bits_of("123456789")), 0xCDE703u);
  EXPECT_EQ(crc24q({}), 0u);
  EXPECT_EQ(crc24q({1}), 0x864CFBu);  // a single 1: the polynomial without its X^24 term
}

TEST(Inav, TheE29WordType1PageOfTheLongmontLogDecodesToItsFields) {
  const UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const SfrbxMessage m = page_at(s, kE29Word1Offset);
  ASSERT_EQ(m.system, 'E');
  ASSERT_EQ(m.prn, 29);
  ASSERT_EQ(m.signal_id, kSigIdGalE1B);
  ASSERT_EQ(m.words.size(), 8u);
  std::string err;
  const auto w = check_inav_page(m.prn, m.signal_id, m.words, err);
  ASSERT_TRUE(w) << err;
  EXPECT_EQ(w->word_type, 1);
  EXPECT_EQ(inav_bits(*w, 6, 10), 40u);            // IODnav (convbin: 40)
  EXPECT_EQ(inav_bits(*w, 16, 14) * 60, 405000u);  // toe, s of the GST week (convbin: 405000, 16:30)
  // sqrt(A) 32 bits at 2^-19: convbin .544060551453D+04.
  EXPECT_NEAR(inav_bits(*w, 94, 32) * std::ldexp(1.0, -19), 5440.60551453, 1e-8);
}

TEST(Inav, TheE29WordType5PageGivesTheGstWeekAsTheGpsWeekMinus1024) {
  const UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const SfrbxMessage m = page_at(s, kE29Word5Offset);
  std::string err;
  const auto w = check_inav_page(m.prn, m.signal_id, m.words, err);
  ASSERT_TRUE(w) << err;
  EXPECT_EQ(w->word_type, 5);
  EXPECT_EQ(inav_bits(*w, 73, 12), 2381u - 1024u);  // GST WN; GPS week 2381 = 2025-08-28
  const double tow_s = inav_bits(*w, 85, 20);
  EXPECT_GT(tow_s, 408640.0);  // the log runs 17:30:40-17:32:53 GPS time of Thursday (408640-408773 s)
  EXPECT_LT(tow_s, 408773.0);
}

TEST(Inav, EveryFlippedBitUnderTheCrcRejectsThePage) {
  const UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const SfrbxMessage m = page_at(s, kE29Word1Offset);
  // Protected: even part bits 0-113, odd part bits 0-81 and the CRC (82-105), at 128 + k.
  std::vector<int> protected_bits;
  for (int k = 0; k < 114; ++k) protected_bits.push_back(k);
  for (int k = 0; k < 106; ++k) protected_bits.push_back(128 + k);
  for (int b : protected_bits) {
    std::vector<std::uint32_t> words = m.words;
    words[static_cast<std::size_t>(b / 32)] ^= 1u << (31 - b % 32);
    std::string err;
    EXPECT_FALSE(check_inav_page(m.prn, m.signal_id, words, err)) << "bit " << b;
    const std::string expected = b == 0 || b == 128   ? "out of order"
                                 : b == 1 || b == 129 ? "alert page"
                                                      : "CRC-24Q fails";
    EXPECT_NE(err.find(expected), std::string::npos) << "bit " << b << ": " << err;
  }
  std::vector<std::uint32_t> short_page(m.words.begin(), m.words.begin() + 7);
  std::string err;
  EXPECT_FALSE(check_inav_page(m.prn, m.signal_id, short_page, err));
  EXPECT_NE(err.find("7 words"), std::string::npos) << err;
}

TEST(Inav, AWordType4FromAnotherSatelliteIsRejected) {
  const UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  for (const UbxFrame& f : s.frames) {
    SfrbxMessage m;
    std::string err;
    if (f.msg_class != 0x02 || f.msg_id != 0x13 || !decode_sfrbx(f, m, err) || m.system != 'E' ||
        m.signal_id != kSigIdGalE1B)
      continue;
    const auto w = check_inav_page(m.prn, m.signal_id, m.words, err);
    ASSERT_TRUE(w) << err;
    if (w->word_type != 4) continue;
    EXPECT_FALSE(check_inav_page(m.prn + 1, m.signal_id, m.words, err));
    EXPECT_NE(err.find("SVID " + std::to_string(m.prn)), std::string::npos) << err;
    return;
  }
  FAIL() << "no word type 4 in the log";
}

TEST(Inav, AFlippedBitInTheLogRejectsThePageAtItsByteOffsetAndIsCounted) {
  UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const UbxLog good = decode_ubx_log(s, "longmont");
  EXPECT_EQ(good.counters.gal_inav_rejected, 0);
  EXPECT_GT(good.counters.gal_inav_words, 300);
  UbxFrame* f = frame_at(s, kE29Word1Offset);
  ASSERT_NE(f, nullptr);
  f->payload[8 + 4 * 1 + 2] ^= 0x01;  // word 1 of the page: a data bit of M0 / e
  const UbxLog bad = decode_ubx_log(s, "longmont");
  EXPECT_EQ(bad.counters.gal_inav_rejected, 1);
  EXPECT_EQ(bad.counters.gal_inav_words, good.counters.gal_inav_words - 1);
  bool named = false;
  for (const ParseError& e : bad.errors)
    named = named || (e.line == kE29Word1Offset && e.message.find("CRC-24Q fails") != std::string::npos &&
                      e.message.find("E29") != std::string::npos);
  EXPECT_TRUE(named);
}

TEST(Inav, TheLongmontLogGivesSevenGalileoSatellitesOnceForEachIssue) {
  const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  std::set<int> prns;
  std::set<std::pair<int, int>> issues;
  int galileo = 0;
  for (const Ephemeris& e : log.ephemerides) {
    if (e.message != NavMessage::kGalInav) continue;  // F/NAV: test_nav_messages.cpp
    ++galileo;
    prns.insert(e.prn);
    EXPECT_TRUE(issues.insert({e.prn, static_cast<int>(e.iode)}).second) << "E" << e.prn << " twice";
    EXPECT_EQ(e.week, 2381);
    EXPECT_EQ(e.toe.week, 2381);
    EXPECT_EQ(e.data_sources, (1 << 0) | (1 << 9));  // E1-B pages only in this log
    if (e.prn == 14) {
      // E14 (GSAT0202, launched into an eccentric orbit): E1-B and E5b signal health 1, "out of
      // service" (OS SIS ICD 5.1.9.3), as convbin's F/NAV record of it has E5a health 1 (field 16).
      EXPECT_EQ(e.health, (1 << 1) | (1 << 7));
      EXPECT_FALSE(is_healthy(e));
      EXPECT_GT(e.e, 0.1);
    } else {
      EXPECT_TRUE(is_healthy(e)) << "E" << e.prn;
      EXPECT_NEAR(e.sqrt_a_sqrtm, 5440.6, 0.5);  // Galileo semi-major axis 29 600 km
    }
    // Every word 1-4 issue the log completes: the toe of each issue lies before the log.
    EXPECT_LT(seconds_between(e.toe, GpsTime{2381, 408640.0}), 0.0);
    EXPECT_GT(seconds_between(e.toe, GpsTime{2381, 408640.0}), -4.0 * 3600.0);
  }
  // E01-E36 seen on E1-B: E07 E08 E13 E14 E26 E29 E33 (convbin of RTKLIB demo5 completes five of
  // them; it wants word types 0-5 of one sub-frame, this decoder words 1-5 in any order).
  EXPECT_EQ(prns, (std::set<int>{7, 8, 13, 14, 26, 29, 33}));
  EXPECT_EQ(log.counters.gal_inav_ephemerides, galileo);
  // E26 and E33 cut over from IODnav 44 to 45 inside the log: words 2 and 4 of 45 meet words 1 and 3 of 44.
  EXPECT_GT(log.counters.gal_iodnav_mismatches, 0);
  EXPECT_TRUE(log.nequick_gal_valid);
  EXPECT_GT(log.nequick_gal[0], 0.0);  // ai0, solar-flux-like, > 0
}

// Field-by-field against convbin (RTKLIB demo5, an independent decoder): the
// RINEX values carry 12 significant digits.
void expect_same(const Ephemeris& mine, const Ephemeris& ref) {
  const std::string who = "E" + std::to_string(ref.prn) + " IODnav " + std::to_string(static_cast<int>(ref.iode));
  auto near = [&](double a, double b, const char* what) {
    EXPECT_NEAR(a, b, 1e-11 * std::abs(b) + 1e-20) << who << " " << what;
  };
  near(mine.af0_s, ref.af0_s, "af0");
  near(mine.af1_sps, ref.af1_sps, "af1");
  near(mine.af2_sps2, ref.af2_sps2, "af2");
  near(mine.crs_m, ref.crs_m, "Crs");
  near(mine.delta_n_radps, ref.delta_n_radps, "delta n");
  near(mine.m0_rad, ref.m0_rad, "M0");
  near(mine.cuc_rad, ref.cuc_rad, "Cuc");
  near(mine.e, ref.e, "e");
  near(mine.cus_rad, ref.cus_rad, "Cus");
  near(mine.sqrt_a_sqrtm, ref.sqrt_a_sqrtm, "sqrt A");
  near(mine.cic_rad, ref.cic_rad, "Cic");
  near(mine.omega0_rad, ref.omega0_rad, "Omega0");
  near(mine.cis_rad, ref.cis_rad, "Cis");
  near(mine.i0_rad, ref.i0_rad, "i0");
  near(mine.crc_m, ref.crc_m, "Crc");
  near(mine.omega_rad, ref.omega_rad, "omega");
  near(mine.omega_dot_radps, ref.omega_dot_radps, "Omega dot");
  near(mine.idot_radps, ref.idot_radps, "IDOT");
  near(mine.accuracy_m, ref.accuracy_m, "SISA");
  near(mine.tgd_s, ref.tgd_s, "BGD E5a/E1");
  near(mine.tgd2_s, ref.tgd2_s, "BGD E5b/E1");
  EXPECT_EQ(mine.health, ref.health) << who;
  EXPECT_EQ(mine.data_sources, ref.data_sources) << who;
  EXPECT_EQ(mine.week, ref.week) << who;
  EXPECT_DOUBLE_EQ(mine.toe_sow_s, ref.toe_sow_s) << who;
  EXPECT_EQ(mine.toe.week, ref.toe.week) << who;
  EXPECT_DOUBLE_EQ(mine.toe.tow_s, ref.toe.tow_s) << who;
  EXPECT_EQ(mine.toc.week, ref.toc.week) << who;
  EXPECT_DOUBLE_EQ(mine.toc.tow_s, ref.toc.tow_s) << who;
  // The same state through ephemeris.cpp, half an hour after toe.
  const GpsTime t = add_seconds(ref.toe, 1800.0);
  const SatelliteState a = satellite_state(mine, t);
  const SatelliteState b = satellite_state(ref, t);
  EXPECT_LT((a.r_ecef_m - b.r_ecef_m).norm(), 1e-3) << who;
  EXPECT_NEAR(a.clock_s, b.clock_s, 1e-14) << who;
  EXPECT_NEAR(l1_group_delay_s(mine), l1_group_delay_s(ref), 1e-20) << who;
}

TEST(Inav, TheLongmontEphemeridesMatchConvbinsRecordsFieldByField) {
  const NavFile ref = read_rinex_nav(convbin_excerpt());
  ASSERT_TRUE(ref.errors.empty()) << ref.errors.front().message;
  ASSERT_EQ(ref.ephemerides.size(), 5u);
  const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  for (const Ephemeris& r : ref.ephemerides) {
    const Ephemeris* mine = nullptr;
    for (const Ephemeris& e : log.ephemerides)
      if (e.message == NavMessage::kGalInav && e.prn == r.prn && e.iode == r.iode && e.toe_sow_s == r.toe_sow_s)
        mine = &e;
    ASSERT_NE(mine, nullptr) << "E" << r.prn << " IODnav " << r.iode << " not decoded";
    expect_same(*mine, r);
  }
}

TEST(Inav, PagesFromE5bIGiveTheSameRecordsWithTheE5bDataSourceBit) {
  // The log has no E5b-I pages; the E1-B pages relabelled as sigId 5 stand in (same layout, ICD 4.3.2).
  UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const UbxLog e1 = decode_ubx_log(s, "longmont");
  for (UbxFrame& f : s.frames)
    if (f.msg_class == 0x02 && f.msg_id == 0x13 && f.payload[0] == 2 && f.payload[2] == kSigIdGalE1B)
      f.payload[2] = kSigIdGalE5bI;
  const UbxLog e5b = decode_ubx_log(s, "longmont");
  EXPECT_EQ(e5b.counters.gal_inav_words, e1.counters.gal_inav_words);
  ASSERT_EQ(e5b.ephemerides.size(), e1.ephemerides.size());
  for (std::size_t k = 0; k < e1.ephemerides.size(); ++k) {
    if (e1.ephemerides[k].message != NavMessage::kGalInav) continue;
    EXPECT_EQ(e5b.ephemerides[k].data_sources, (1 << 2) | (1 << 9));
    EXPECT_EQ(e5b.ephemerides[k].m0_rad, e1.ephemerides[k].m0_rad);
    EXPECT_TRUE(select_ephemeris(e5b.ephemerides, 'E', e1.ephemerides[k].prn, e1.ephemerides[k].toe) != nullptr ||
                !is_healthy(e1.ephemerides[k]));
  }
}

TEST(Inav, E1PseudorangesSelectTheInavRecordAndItsE1E5bGroupDelay) {
  const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  const GpsTime t{2381, 408700.0};
  EXPECT_EQ(select_ephemeris(log.ephemerides, 'E', 14, t), nullptr);  // out of service
  for (int prn : {7, 8, 13, 26, 29, 33}) {
    const Ephemeris* e = select_ephemeris(log.ephemerides, 'E', prn, t);
    ASSERT_NE(e, nullptr) << "E" << prn;
    EXPECT_DOUBLE_EQ(l1_group_delay_s(*e), e->tgd2_s) << "E" << prn;  // OS SIS ICD 5.1.5: BGD(E1,E5b) with I/NAV
    EXPECT_NE(e->tgd2_s, 0.0) << "E" << prn;
  }
}

TEST(Inav, SinglePointWithGpsAndGalileoFromTheLogAloneIsNoWorseThanGpsAlone) {
  const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  const std::vector<PosEpoch> truth =
      epochs_with_quality(read_pos(test::real_data("walk-longmont-2025/gnss_1730_sf.pos")), 1);
  auto rms = [&](const std::string& systems, int& solved) {
    SppRunOptions o;
    o.measurements.systems = systems;
    const SppRunSummary s = run_spp(obs_file_from_ubx(log), nav_file_from_ubx(log), o);
    solved = s.solved;
    std::vector<GpsTime> times;
    std::vector<wns::nav::Geodetic> track;
    for (const EpochSolution& e : s.solutions) {
      times.push_back(e.time);
      track.push_back(wns::nav::geodetic_from_ecef(e.result.r_ecef_m));
    }
    return horizontal_errors(times, track, truth);
  };
  int solved_g = 0;
  int solved_ge = 0;
  const TrackErrorStats g = rms("G", solved_g);
  const TrackErrorStats ge = rms("GE", solved_ge);
  std::printf("  single point horizontal RMS: G %.2f m (%d epochs), G,E %.2f m (%d epochs); RTKLIB GPS L1 8.5 m\n",
              g.horizontal_rms_m, g.epochs, ge.horizontal_rms_m, ge.epochs);
  EXPECT_GE(solved_ge, solved_g);
  EXPECT_GT(ge.epochs, 300);
  // Measured: G 8.32 m, G,E 8.22 m over the 347 Q = 1 epochs (and 536 solved epochs against 528);
  // RTKLIB GPS L1 single point 8.5 m. No ionosphere model (no Klobuchar in the log): the
  // Galileo ranges add geometry, not accuracy. Bound = measured + 0.2 m.
  EXPECT_LE(ge.horizontal_rms_m, 8.42);
  EXPECT_LT(ge.horizontal_rms_m, g.horizontal_rms_m);
}

}  // namespace
}  // namespace wns::gnss

// The navigation messages beyond LNAV and I/NAV decoded from the Longmont
// log's RXM-SFRBX (GPS CNAV on L2C and L5, Galileo F/NAV on E5a, BeiDou D1 on
// B3I and B-CNAV1 on B1C), compared with an independent decoder's records
// (convbin) and with the same satellites' records from the other messages.
#include "data_files.hpp"

#include <wns/gnss/beidou_nav.hpp>
#include <wns/gnss/cnav.hpp>
#include <wns/gnss/fnav.hpp>
#include <wns/gnss/nav_bits.hpp>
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

std::string convbin_bds_excerpt() { return std::string(WNS_GNSS_TEST_DATA_DIR) + "/longmont_bds_d1_convbin.rnx"; }

const UbxLog& longmont() {
  static const UbxLog log = read_ubx_log(test::real_data(kLongmontUbx));
  return log;
}

std::vector<const Ephemeris*> records(const UbxLog& log, NavMessage message) {
  std::vector<const Ephemeris*> out;
  for (const Ephemeris& e : log.ephemerides)
    if (e.message == message) out.push_back(&e);
  return out;
}

// Satellites of a system with a healthy record of the given messages, and the
// GPS time of the RAWX epoch at or before the first such record completed.
struct Coverage {
  std::set<int> satellites;
  GpsTime first{0, 0.0};
};
Coverage coverage(const UbxLog& log, char system, const std::set<NavMessage>& messages) {
  Coverage c;
  long first_line = -1;
  for (const Ephemeris& e : log.ephemerides) {
    if (e.system != system || !messages.count(e.message) || !is_healthy(e)) continue;
    c.satellites.insert(e.prn);
    if (first_line < 0 || e.line < first_line) first_line = e.line;
  }
  // RAWX epochs in stream order: the last one before the completing frame.
  const UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  std::size_t k = 0;
  for (const UbxFrame& f : s.frames) {
    if (f.offset > first_line) break;
    if (f.msg_class == 0x02 && f.msg_id == 0x15 && k < log.rawx.size()) c.first = log.rawx[k++].time;
  }
  return c;
}

std::string names(char system, const std::set<int>& prns) {
  std::string out;
  for (int p : prns) out += std::string(out.empty() ? "" : " ") + system + (p < 10 ? "0" : "") + std::to_string(p);
  return out;
}

// Flips one bit of the first SFRBX of (gnssId, sigId) with the given word count; returns its offset.
long corrupt_first(UbxStream& s, int gnss_id, int sig_id, std::size_t words, std::size_t byte) {
  for (UbxFrame& f : s.frames) {
    if (f.msg_class == 0x02 && f.msg_id == 0x13 && f.payload[0] == gnss_id && f.payload[2] == sig_id &&
        f.payload[4] == words) {
      f.payload[8 + byte] ^= 0x10;
      return f.offset;
    }
  }
  return -1;
}

bool has_error_at(const UbxLog& log, long offset, const std::string& text) {
  for (const ParseError& e : log.errors)
    if (e.line == offset && e.message.find(text) != std::string::npos) return true;
  return false;
}

const Ephemeris* first_record(const UbxLog& log, char system, int prn, NavMessage message) {
  for (const Ephemeris& e : log.ephemerides)
    if (e.system == system && e.prn == prn && e.message == message) return &e;
  return nullptr;
}

// Position difference (m) and single-frequency clock difference (s) of two records at t.
struct Difference {
  double position_m;
  double clock_s;
};
Difference difference(const Ephemeris& a, const Ephemeris& b, const GpsTime& t) {
  const SatelliteState sa = satellite_state(a, t);
  const SatelliteState sb = satellite_state(b, t);
  return {(sa.r_ecef_m - sb.r_ecef_m).norm(), (sa.clock_s - l1_group_delay_s(a)) - (sb.clock_s - l1_group_delay_s(b))};
}

const GpsTime kLogMiddle{2381, 408700.0};  // 17:31:40 GPST, within the log

}  // namespace

TEST(NavBits, FieldsAreReadFirstBitFirstAndSignExtended) {
  const std::vector<std::uint32_t> w = {0x8B000000u, 0x80000001u};
  EXPECT_EQ(nav_field(w.data(), w.size(), 0, 8), 0x8Bu);
  EXPECT_EQ(nav_field(w.data(), w.size(), 31, 2), 0x1u);      // bit 31 of word 0 (0) and bit 0 of word 1 (1)
  EXPECT_EQ(nav_signed_field(w.data(), w.size(), 0, 4), -8);  // 1000b
  EXPECT_EQ(nav_signed(w, 32, 1, 3), -8.0);                   // 1b as a 1-bit signed field, times 2^3
  EXPECT_EQ(nav_field(w.data(), w.size(), 60, 8), 0u);        // past the end: 0, never read
  EXPECT_EQ(nav_sign_extend(0x3FFFFu, 18), -1);
}

// BCH(15,11,1), g(X) = X^4 + X + 1: X^4 mod g = X + 1 (0011b); X^14 mod g = X^3 + 1 (1001b).
TEST(BeidouNav, BchParityIsTheRemainderByX4PlusXPlus1AndEverySingleBitErrorIsCaught) {
  EXPECT_EQ(bds_bch_parity(0), 0u);
  EXPECT_EQ(bds_bch_parity(1), 0x3u);
  EXPECT_EQ(bds_bch_parity(0x400), 0x9u);
  for (std::uint32_t info : {0x001u, 0x2A5u, 0x7FFu, 0x712u}) {
    const std::uint32_t cw = (info << 4) | bds_bch_parity(info);
    EXPECT_TRUE(bds_bch_ok(cw));
    for (int k = 0; k < 15; ++k) EXPECT_FALSE(bds_bch_ok(cw ^ (1u << k))) << info << " bit " << k;
  }
  EXPECT_TRUE(is_bds_geo(1) && is_bds_geo(5) && is_bds_geo(59) && is_bds_geo(63));
  EXPECT_FALSE(is_bds_geo(6) || is_bds_geo(21) || is_bds_geo(58));
}

// convbin (Debian rtklib 2.4.3.b34) decodes eight of the log's D1 ephemerides;
// the records agree to the 12 digits RINEX prints.
TEST(BeidouNav, TheLongmontD1EphemeridesMatchConvbinsRecordsFieldByField) {
  const NavFile ref = read_rinex_nav(convbin_bds_excerpt());
  ASSERT_TRUE(ref.errors.empty()) << ref.errors.front().message;
  ASSERT_EQ(ref.ephemerides.size(), 8u);
  for (const Ephemeris& r : ref.ephemerides) {
    const Ephemeris* e = first_record(longmont(), 'C', r.prn, NavMessage::kBdsD1);
    ASSERT_NE(e, nullptr) << "C" << r.prn;
    const std::string who = "C" + std::to_string(r.prn);
    EXPECT_EQ(e->toe.week, r.toe.week) << who;
    EXPECT_EQ(e->toe.tow_s, r.toe.tow_s) << who;
    EXPECT_EQ(e->toc.tow_s, r.toc.tow_s) << who;
    EXPECT_EQ(e->week, r.week) << who;
    EXPECT_EQ(e->toe_sow_s, r.toe_sow_s) << who;
    EXPECT_EQ(e->iode, r.iode) << who;
    EXPECT_EQ(e->health, r.health) << who;
    // URAI 0: BDS-SIS-ICD-B1I-3.0 5.2.4.5 gives URA <= 2.4 m (the LNAV table); convbin writes 2.0 by its own.
    EXPECT_EQ(r.accuracy_m, 2.0) << who;
    EXPECT_EQ(e->accuracy_m, 2.4) << who;
    const double pairs[][2] = {{e->af0_s, r.af0_s},
                               {e->af1_sps, r.af1_sps},
                               {e->af2_sps2, r.af2_sps2},
                               {e->crs_m, r.crs_m},
                               {e->delta_n_radps, r.delta_n_radps},
                               {e->m0_rad, r.m0_rad},
                               {e->cuc_rad, r.cuc_rad},
                               {e->e, r.e},
                               {e->cus_rad, r.cus_rad},
                               {e->sqrt_a_sqrtm, r.sqrt_a_sqrtm},
                               {e->cic_rad, r.cic_rad},
                               {e->omega0_rad, r.omega0_rad},
                               {e->cis_rad, r.cis_rad},
                               {e->i0_rad, r.i0_rad},
                               {e->crc_m, r.crc_m},
                               {e->omega_rad, r.omega_rad},
                               {e->omega_dot_radps, r.omega_dot_radps},
                               {e->idot_radps, r.idot_radps},
                               {e->tgd_s, r.tgd_s},
                               {e->tgd2_s, r.tgd2_s}};
    for (std::size_t k = 0; k < std::size(pairs); ++k)
      EXPECT_NEAR(pairs[k][0], pairs[k][1], 1e-11 * std::abs(pairs[k][1]) + 1e-20) << who << " field " << k;
    EXPECT_LT(difference(*e, r, kLogMiddle).position_m, 1e-3) << who;
  }
}

// GPS CNAV (types 10, 11, 30-37 from L2C and L5) against LNAV of the same
// satellites: the orbits agree within 5 m (measured 0.06-0.81 m: G10's two
// records are of different data sets, toe 408600 and 410400) and the L1 C/A
// clocks (CNAV: TGD - ISC_L1C/A) within 1 ns (measured 0.15-0.77 ns).
TEST(Cnav, TheLongmontCnavEphemeridesAgreeWithLnavOfTheSameSatellites) {
  const UbxLog& log = longmont();
  EXPECT_EQ(log.counters.gps_cnav_rejected, 0);
  EXPECT_EQ(log.counters.gps_cnav_messages, 148);  // 40 on L2 CM, 108 on L5 I
  const auto cnav = records(log, NavMessage::kGpsCnav);
  std::set<int> prns;
  for (const Ephemeris* e : cnav) prns.insert(e->prn);
  EXPECT_EQ(names('G', prns), "G08 G10 G18 G23 G24 G27 G32");
  int compared = 0;
  for (const Ephemeris* e : cnav) {
    EXPECT_TRUE(is_healthy(*e)) << "G" << e->prn;
    EXPECT_EQ(e->health & 0x4, 0) << "G" << e->prn;  // L1 healthy
    EXPECT_NE(e->a_dot_mps, 0.0);
    EXPECT_GT(e->accuracy_m, 0.0);
    const Ephemeris* l = first_record(log, 'G', e->prn, NavMessage::kGpsLnav);
    if (!l) continue;
    const Difference d = difference(*e, *l, e->toe);
    EXPECT_LT(d.position_m, 5.0) << "G" << e->prn;
    EXPECT_LT(std::abs(d.clock_s), 1e-9) << "G" << e->prn;
    ++compared;
  }
  EXPECT_EQ(compared, 4);  // G10, G23, G27, G32 have LNAV too
}

TEST(Cnav, UraIndicesFollowTheCnavFormula) {
  EXPECT_DOUBLE_EQ(cnav_ura_m(0), 2.0);
  EXPECT_DOUBLE_EQ(cnav_ura_m(-2), 1.0);
  EXPECT_DOUBLE_EQ(cnav_ura_m(6), 16.0);
  EXPECT_DOUBLE_EQ(cnav_ura_m(7), 32.0);
  EXPECT_EQ(cnav_ura_m(-16), -1.0);
  EXPECT_EQ(cnav_ura_m(15), -1.0);
}

// F/NAV and I/NAV of one IODnav broadcast one orbit (0 m apart) and their E1
// clocks (F/NAV with BGD(E1,E5a), I/NAV with BGD(E1,E5b)) agree within 1.5 ns
// (measured 0.50-0.82 ns).
TEST(Fnav, TheLongmontFnavEphemeridesAgreeWithInavOfTheSameIodnav) {
  const UbxLog& log = longmont();
  EXPECT_EQ(log.counters.gal_fnav_rejected, 0);
  EXPECT_EQ(log.counters.gal_fnav_pages, 98);
  int same_issue = 0;
  for (const Ephemeris* f : records(log, NavMessage::kGalFnav)) {
    EXPECT_EQ(f->data_sources, 0x102);
    EXPECT_DOUBLE_EQ(l1_group_delay_s(*f), f->tgd_s);
    for (const Ephemeris* i : records(log, NavMessage::kGalInav)) {
      if (i->prn != f->prn || i->iode != f->iode) continue;
      const Difference d = difference(*f, *i, f->toe);
      EXPECT_LT(d.position_m, 1e-6) << "E" << f->prn;
      EXPECT_LT(std::abs(d.clock_s), 1.5e-9) << "E" << f->prn;
      ++same_issue;
    }
  }
  EXPECT_EQ(same_issue, 7);
  EXPECT_TRUE(log.nequick_gal_valid);
  EXPECT_GT(log.nequick_gal[0], 0.0);  // ai0 (solar flux level, sfu)
}

TEST(Fnav, GalileoSelectionFallsBackToFnavOnlyWhenNoInavRecordIsWithinItsAge) {
  const UbxLog& log = longmont();
  std::vector<Ephemeris> fnav_only;
  for (const Ephemeris* f : records(log, NavMessage::kGalFnav)) fnav_only.push_back(*f);
  ASSERT_FALSE(fnav_only.empty());
  const Ephemeris& any = fnav_only.back();  // E08, healthy
  ASSERT_TRUE(is_healthy(any)) << "E" << any.prn;
  const Ephemeris* e = select_ephemeris(fnav_only, 'E', any.prn, any.toe);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->message, NavMessage::kGalFnav);
  EphemerisSelection strict;
  strict.galileo_other_message = false;
  EXPECT_EQ(select_ephemeris(fnav_only, 'E', any.prn, any.toe, strict), nullptr);
  const Ephemeris* with_inav = select_ephemeris(log.ephemerides, 'E', 26, kLogMiddle);
  ASSERT_NE(with_inav, nullptr);
  EXPECT_EQ(with_inav->message, NavMessage::kGalInav);
}

// B-CNAV1 (B1C) and D1 (B3I) of the same satellites: orbits within 0.5 m
// (measured 0.03-0.13 m) and the broadcast clocks, both referred to B3I,
// within 1 ns before the group delays (which are of different signals).
TEST(BeidouNav, TheLongmontBcnav1EphemeridesAgreeWithD1OfTheSameSatellites) {
  const UbxLog& log = longmont();
  EXPECT_EQ(log.counters.bds_cnav1_rejected, 0);
  EXPECT_EQ(log.counters.bds_cnav1_subframes, 51);
  int compared = 0;
  for (const Ephemeris* b : records(log, NavMessage::kBdsCnav1)) {
    const Ephemeris* d1 = first_record(log, 'C', b->prn, NavMessage::kBdsD1);
    if (!d1) continue;
    const SatelliteState sb = satellite_state(*b, kLogMiddle);
    const SatelliteState sd = satellite_state(*d1, kLogMiddle);
    EXPECT_LT((sb.r_ecef_m - sd.r_ecef_m).norm(), 0.5) << "C" << b->prn;
    EXPECT_LT(std::abs(sb.clock_s - sd.clock_s), 1e-9) << "C" << b->prn;
    ++compared;
  }
  EXPECT_EQ(compared, 7);
  // Not selected for B1I pseudoranges unless asked for.
  std::vector<Ephemeris> only;
  for (const Ephemeris* b : records(log, NavMessage::kBdsCnav1)) only.push_back(*b);
  EXPECT_EQ(select_ephemeris(only, 'C', only.front().prn, kLogMiddle), nullptr);
  EphemerisSelection with;
  with.beidou_bcnav = true;
  EXPECT_NE(select_ephemeris(only, 'C', only.front().prn, kLogMiddle, with), nullptr);
}

// The cold start of the Longmont log: satellites with a healthy ephemeris,
// and from when, with LNAV and I/NAV only and with every message decoded.
TEST(NavMessages, EveryMessageGivesTheColdStartMoreSatellitesSooner) {
  const UbxLog& log = longmont();
  struct Row {
    char system;
    std::set<NavMessage> before, after;
  };
  const Row rows[] = {
      {'G', {NavMessage::kGpsLnav}, {NavMessage::kGpsLnav, NavMessage::kGpsCnav}},
      {'E', {NavMessage::kGalInav}, {NavMessage::kGalInav, NavMessage::kGalFnav}},
      {'C', {}, {NavMessage::kBdsD1, NavMessage::kBdsD2}},
  };
  const GpsTime start = log.rawx.front().time;
  std::map<char, std::pair<std::size_t, std::size_t>> counts;
  for (const Row& r : rows) {
    const Coverage b = coverage(log, r.system, r.before);
    const Coverage a = coverage(log, r.system, r.after);
    std::printf("[ figures  ] %c before: %zu (%s)%s%.1f s; after: %zu (%s), first at %.1f s\n", r.system,
                b.satellites.size(), names(r.system, b.satellites).c_str(), b.satellites.empty() ? "" : ", first at ",
                b.satellites.empty() ? 0.0 : seconds_between(b.first, start), a.satellites.size(),
                names(r.system, a.satellites).c_str(), seconds_between(a.first, start));
    counts[r.system] = {b.satellites.size(), a.satellites.size()};
    EXPECT_TRUE(std::includes(a.satellites.begin(), a.satellites.end(), b.satellites.begin(), b.satellites.end()));
    if (!b.satellites.empty()) {
      EXPECT_LE(seconds_between(a.first, b.first), 0.0) << r.system;
    }
  }
  // B-CNAV1 records (no health decoded, so not counted above): the satellites and the first one.
  const Coverage b1c = coverage(log, 'C', {NavMessage::kBdsCnav1});
  std::printf("[ figures  ] C B-CNAV1 (health not decoded): %zu (%s), first at %.1f s\n", b1c.satellites.size(),
              names('C', b1c.satellites).c_str(), seconds_between(b1c.first, start));
  EXPECT_EQ(counts['G'], std::make_pair(std::size_t{4}, std::size_t{7}));
  // F/NAV completes no satellite I/NAV does not (E19 sent page types 4 and 5 only; E14 is unhealthy on both).
  EXPECT_EQ(counts['E'], std::make_pair(std::size_t{6}, std::size_t{6}));
  EXPECT_EQ(counts['C'],
            std::make_pair(std::size_t{0}, std::size_t{7}));  // C50: SatH1 = 1; C36: its subframe 2 was bad
  EXPECT_EQ(b1c.satellites.size(), 8u);
}

// GPS-only single point on the cold start: with LNAV alone (as before CNAV
// was decoded, and no Klobuchar parameters) and with LNAV + CNAV (and CNAV
// type 30's Klobuchar parameters). Measured: 528 against all 536 epochs
// solved. (The offline run takes the ephemerides of the whole log, so both
// solve the first epoch; when ephemerides arrive in a cold start is what
// EveryMessageGivesTheColdStartMoreSatellitesSooner measures.)
TEST(NavMessages, CnavEphemeridesLetGpsAloneSolveFromTheFirstEpochs) {
  const UbxLog& log = longmont();
  NavFile all = nav_file_from_ubx(log);
  NavFile lnav_only = all;
  lnav_only.klobuchar_gps = KlobucharParameters();
  lnav_only.ephemerides.clear();
  for (const Ephemeris& e : all.ephemerides)
    if (e.message != NavMessage::kGpsCnav) lnav_only.ephemerides.push_back(e);
  SppRunOptions o;
  o.measurements.systems = "G";
  SppRunOptions with_cnav = o;
  with_cnav.measurements.selection.gps_cnav = true;  // CNAV records are off by default (ephemeris.hpp)
  const ObsFile obs = obs_file_from_ubx(log);
  const SppRunSummary before = run_spp(obs, lnav_only, o);
  const SppRunSummary after = run_spp(obs, all, with_cnav);
  EXPECT_EQ(run_spp(obs, all, o).solved, before.solved) << "CNAV records taken although not asked for";
  ASSERT_FALSE(before.solutions.empty());
  ASSERT_FALSE(after.solutions.empty());
  const GpsTime start = obs.epochs.front().time;
  const double first_before_s = seconds_between(before.solutions.front().time, start);
  const double first_after_s = seconds_between(after.solutions.front().time, start);
  std::printf(
      "[ figures  ] GPS-only single point: LNAV %d epochs solved, first at %.1f s; LNAV+CNAV %d, first at %.1f s\n",
      before.solved, first_before_s, after.solved, first_after_s);
  EXPECT_GE(after.solved, before.solved);
  EXPECT_EQ(after.solved, static_cast<int>(obs.epochs.size()));
  EXPECT_LE(first_after_s, first_before_s);
}

// A flipped bit costs its message: counted, reported at the frame's byte offset.
TEST(NavMessages, ACorruptedMessageOfEachKindIsRejectedAtItsByteOffset) {
  const UbxLog& clean = longmont();
  UbxStream s = read_ubx(test::real_data(kLongmontUbx));
  const long cnav = corrupt_first(s, 0, kSigIdGpsL5I, 10, 13);
  const long fnav = corrupt_first(s, 2, kSigIdGalE5aI, 8, 9);
  const long d1 = corrupt_first(s, 3, kSigIdBdsB3I, 10, 21);
  const long bcnav1 = corrupt_first(s, 3, kSigIdBdsB1Cd, 19, 40);
  const UbxLog log = decode_ubx_log(s, "longmont");
  EXPECT_EQ(log.counters.gps_cnav_rejected, 1);
  EXPECT_EQ(log.counters.gal_fnav_rejected, 1);
  EXPECT_EQ(log.counters.bds_rejected, clean.counters.bds_rejected + 1);
  EXPECT_EQ(log.counters.bds_cnav1_rejected, 1);
  EXPECT_TRUE(has_error_at(log, cnav, "CRC-24Q fails"));
  EXPECT_TRUE(has_error_at(log, fnav, "CRC-24Q fails"));
  EXPECT_TRUE(has_error_at(log, d1, "word 6 fails its BCH(15,11,1) parity"));
  EXPECT_TRUE(has_error_at(log, bcnav1, "CRC-24Q fails"));
  EXPECT_EQ(log.counters.sfrbx_messages(), clean.counters.sfrbx_messages());
}

}  // namespace wns::gnss

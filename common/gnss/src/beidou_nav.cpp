#include "wns/gnss/beidou_nav.hpp"

#include "broadcast_fields.hpp"
#include "wns/gnss/lnav.hpp"
#include "wns/gnss/nav_bits.hpp"
#include "wns/nav/constants.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

constexpr double kPi = nav::kGnssIcdPi;     // semicircles to rad
constexpr std::uint32_t kPreamble = 0x712;  // 11100010010 (5.2.3)
constexpr std::uint32_t kGenerator = 0x13;  // g(X) = X^4 + X + 1 (5.1.3)
constexpr std::size_t kWords = 10;
constexpr int kBdtWeekModulus = 8192;      // 13-bit WN
constexpr double kD1SubframeStep_s = 6.0;  // 5.2.2: one D1 subframe every 6 s
constexpr double kD2FrameStep_s = 3.0;     // 5.3.1: one D2 frame (one page of subframe 1) every 3 s

std::string sat_name(int prn) { return "BeiDou C" + std::string(prn < 10 ? "0" : "") + std::to_string(prn); }

// Field of a subframe's information bits, and a field split over two
// subframes or pages (hi_n MSBs, then lo_n LSBs).
std::uint64_t field(const BdsSubframe& sf, int first, int n) {
  return nav_field(sf.info.data(), sf.info.size(), first, n);
}
double sfield(const BdsSubframe& sf, int first, int n, int scale_exp) {
  return std::ldexp(static_cast<double>(nav_sign_extend(field(sf, first, n), n)), scale_exp);
}
double ufield(const BdsSubframe& sf, int first, int n, int scale_exp) {
  return std::ldexp(static_cast<double>(field(sf, first, n)), scale_exp);
}
std::uint64_t joined(const BdsSubframe& hi, int hi_first, int hi_n, const BdsSubframe& lo, int lo_first, int lo_n) {
  return (field(hi, hi_first, hi_n) << lo_n) | field(lo, lo_first, lo_n);
}
double sjoined(const BdsSubframe& hi, int hi_first, int hi_n, const BdsSubframe& lo, int lo_first, int lo_n,
               int scale_exp) {
  return std::ldexp(static_cast<double>(nav_sign_extend(joined(hi, hi_first, hi_n, lo, lo_first, lo_n), hi_n + lo_n)),
                    scale_exp);
}

void append_bits(BdsSubframe& sf, int& at, std::uint32_t v, int n) {
  for (int k = n - 1; k >= 0; --k, ++at) {
    if ((v >> k) & 1u) sf.info[static_cast<std::size_t>(at / 32)] |= 1u << (31 - at % 32);
  }
}

}  // namespace

void place_bdt_times(Ephemeris& e, int bdt_week_broadcast, double sow_s, double toc_s, int reference_week) {
  const int bdt_week =
      resolve_week(bdt_week_broadcast, kBdtWeekModulus, reference_week > 0 ? reference_week - kBdtWeekOffset : 0);
  const GpsTime tx_bdt{bdt_week, sow_s};
  const GpsTime toe_bdt = within_half_week_of(GpsTime{bdt_week, e.toe_sow_s}, tx_bdt);
  const GpsTime toc_bdt = within_half_week_of(GpsTime{bdt_week, toc_s}, tx_bdt);
  e.week = toe_bdt.week;
  e.transmission_sow_s = sow_s;
  e.toe = gps_time_from_bdt(toe_bdt.week, toe_bdt.tow_s);
  e.toc = gps_time_from_bdt(toc_bdt.week, toc_bdt.tow_s);
}

std::uint32_t bds_bch_parity(std::uint32_t info_11) {
  // 5.1.3: the remainder of m(X) X^4 divided by g(X).
  std::uint32_t r = (info_11 & 0x7FFu) << 4;
  for (int k = 14; k >= 4; --k) {
    if ((r >> k) & 1u) r ^= kGenerator << (k - 4);
  }
  return r & 0xFu;
}

bool bds_bch_ok(std::uint32_t codeword_15) { return bds_bch_parity(codeword_15 >> 4) == (codeword_15 & 0xFu); }

bool is_bds_geo(int prn) { return (prn >= 1 && prn <= 5) || (prn >= 59 && prn <= 63); }

std::optional<BdsSubframe> check_bds_subframe(int prn, int signal_id, const std::vector<std::uint32_t>& words,
                                              std::string& error) {
  const std::string who = sat_name(prn) + " (sigId " + std::to_string(signal_id) + ")";
  if (!word_count_ok(words, kWords, who, "a D1/D2 subframe", error)) return std::nullopt;
  BdsSubframe sf;
  sf.prn = prn;
  sf.signal_id = signal_id;
  sf.d2 = is_bds_geo(prn);
  int at = 0;
  const std::uint32_t w1 = words[0] & 0x3FFFFFFFu;
  if (!bds_bch_ok(w1 & 0x7FFFu)) {
    error = who + ": word 1 fails its BCH(15,11,1) parity";
    return std::nullopt;
  }
  append_bits(sf, at, w1 >> 4, 26);
  for (std::size_t k = 1; k < kWords; ++k) {
    const std::uint32_t w = words[k] & 0x3FFFFFFFu;
    const std::uint32_t info1 = (w >> 19) & 0x7FFu;
    const std::uint32_t info2 = (w >> 8) & 0x7FFu;
    if (!bds_bch_ok((info1 << 4) | ((w >> 4) & 0xFu)) || !bds_bch_ok((info2 << 4) | (w & 0xFu))) {
      error = who + ": word " + std::to_string(k + 1) + " fails its BCH(15,11,1) parity";
      return std::nullopt;
    }
    append_bits(sf, at, info1, 11);
    append_bits(sf, at, info2, 11);
  }
  if (field(sf, 0, 11) != kPreamble) {
    error = who + ": no preamble in word 1";
    return std::nullopt;
  }
  sf.frame_id = static_cast<int>(field(sf, 15, 3));
  sf.sow_s = static_cast<double>(field(sf, 18, 20));
  if (sf.frame_id < 1 || sf.frame_id > 5 || sf.sow_s >= kSecondsPerWeek_s) {
    error = who + ": FraID " + std::to_string(sf.frame_id) + ", SOW " + std::to_string(static_cast<long>(sf.sow_s)) +
            " are not those of a subframe";
    return std::nullopt;
  }
  if (sf.d2 && sf.frame_id == 1) {
    sf.page = static_cast<int>(field(sf, 38, 4));
    if (sf.page < 1 || sf.page > 10) {
      error = who + ": D2 subframe 1 page number " + std::to_string(sf.page) + " outside 1-10";
      return std::nullopt;
    }
  }
  return sf;
}

// The clock header that D1 subframe 1 and D2 page 1 share, from bit `at`:
// SatH1 1, AODC 5, URAI 4, WN 13, toc 17 (8 s), TGD1 10, TGD2 10 (0.1 ns).
struct ClockHeader {
  int wn = 0;
  double toc_s = 0.0;
};
static ClockHeader clock_header(const BdsSubframe& s, int at, Ephemeris& e) {
  e.health = static_cast<int>(field(s, at, 1));
  e.iodc = static_cast<double>(field(s, at + 1, 5));
  e.accuracy_m = lnav_ura_m(static_cast<int>(field(s, at + 6, 4)));
  e.tgd_s = sfield(s, at + 40, 10, 0) * 0.1e-9;
  e.tgd2_s = sfield(s, at + 50, 10, 0) * 0.1e-9;
  return {static_cast<int>(field(s, at + 10, 13)), ufield(s, at + 23, 17, 3)};
}

// Field offsets below are those of the 224 information bits (word 1: 0-25,
// word k >= 2: 26 + 22 (k - 2) onwards), from the bit allocation of
// BDS-SIS-ICD-B1I-3.0 5.2.3 (D1, Figures 5-6 to 5-8) and 5.3.2 (D2 subframe 1
// pages); scale factors of 5.2.4 (Tables 5-6, 5-7, 5-11).
Ephemeris bds_d1_ephemeris(const BdsSubframe& s1, const BdsSubframe& s2, const BdsSubframe& s3, int reference_week) {
  Ephemeris e;
  e.system = 'C';
  e.prn = s1.prn;
  e.message = NavMessage::kBdsD1;
  // Subframe 1: the clock header (below), then ionosphere 64, a2 11, a0 24, a1 22, AODE 5.
  const ClockHeader h = clock_header(s1, 38, e);
  e.af2_sps2 = sfield(s1, 162, 11, -66);
  e.af0_s = sfield(s1, 173, 24, -33);
  e.af1_sps = sfield(s1, 197, 22, -50);
  e.iode = static_cast<double>(field(s1, 219, 5));
  // Subframe 2: delta n 16, Cuc 18, M0 32, e 32, Cus 18, Crc 18, Crs 18, sqrt(A) 32, toe 2 MSBs.
  e.delta_n_radps = sfield(s2, 38, 16, -43) * kPi;
  e.cuc_rad = sfield(s2, 54, 18, -31);
  e.m0_rad = sfield(s2, 72, 32, -31) * kPi;
  e.e = ufield(s2, 104, 32, -33);
  e.cus_rad = sfield(s2, 136, 18, -31);
  e.crc_m = sfield(s2, 154, 18, -6);
  e.crs_m = sfield(s2, 172, 18, -6);
  e.sqrt_a_sqrtm = ufield(s2, 190, 32, -19);
  // Subframe 3: toe 15 LSBs, i0 32, Cic 18, Omega dot 24, Cis 18, IDOT 14, Omega0 32, omega 32.
  e.toe_sow_s = static_cast<double>(joined(s2, 222, 2, s3, 38, 15)) * 8.0;
  e.i0_rad = sfield(s3, 53, 32, -31) * kPi;
  e.cic_rad = sfield(s3, 85, 18, -31);
  e.omega_dot_radps = sfield(s3, 103, 24, -43) * kPi;
  e.cis_rad = sfield(s3, 127, 18, -31);
  e.idot_radps = sfield(s3, 145, 14, -43) * kPi;
  e.omega0_rad = sfield(s3, 159, 32, -31) * kPi;
  e.omega_rad = sfield(s3, 191, 32, -31) * kPi;
  place_bdt_times(e, h.wn, s1.sow_s, h.toc_s, reference_week);
  return e;
}

Ephemeris bds_d2_ephemeris(const std::array<BdsSubframe, 10>& pg, int reference_week) {
  const BdsSubframe& p1 = pg[0];
  Ephemeris e;
  e.system = 'C';
  e.prn = p1.prn;
  e.message = NavMessage::kBdsD2;
  // Page 1: the clock header (below), 4 bits later than in D1 subframe 1.
  const ClockHeader h = clock_header(p1, 42, e);
  // Page 3: a0 24, a1 4 MSBs. Page 4: a1 18 LSBs, a2 11, AODE 5, delta n 16, Cuc 14 MSBs.
  e.af0_s = sfield(pg[2], 80, 24, -33);
  e.af1_sps = sjoined(pg[2], 104, 4, pg[3], 42, 18, -50);
  e.af2_sps2 = sfield(pg[3], 60, 11, -66);
  e.iode = static_cast<double>(field(pg[3], 71, 5));
  e.delta_n_radps = sfield(pg[3], 76, 16, -43) * kPi;
  // Page 5: Cuc 4 LSBs, M0 32, Cus 18, e 10 MSBs. Page 6: e 22 LSBs, sqrt(A) 32, Cic 10 MSBs.
  e.cuc_rad = sjoined(pg[3], 92, 14, pg[4], 42, 4, -31);
  e.m0_rad = sfield(pg[4], 46, 32, -31) * kPi;
  e.cus_rad = sfield(pg[4], 78, 18, -31);
  e.e = static_cast<double>(joined(pg[4], 96, 10, pg[5], 42, 22)) * std::ldexp(1.0, -33);
  e.sqrt_a_sqrtm = ufield(pg[5], 64, 32, -19);
  // Page 7: Cic 8 LSBs, Cis 18, toe 17, i0 21 MSBs. Page 8: i0 11 LSBs, Crc 18, Crs 18, Omega dot 19 MSBs.
  e.cic_rad = sjoined(pg[5], 96, 10, pg[6], 42, 8, -31);
  e.cis_rad = sfield(pg[6], 50, 18, -31);
  e.toe_sow_s = ufield(pg[6], 68, 17, 3);
  e.i0_rad = sjoined(pg[6], 85, 21, pg[7], 42, 11, -31) * kPi;
  e.crc_m = sfield(pg[7], 53, 18, -6);
  e.crs_m = sfield(pg[7], 71, 18, -6);
  // Page 9: Omega dot 5 LSBs, Omega0 32, omega 27 MSBs. Page 10: omega 5 LSBs, IDOT 14.
  e.omega_dot_radps = sjoined(pg[7], 89, 19, pg[8], 42, 5, -43) * kPi;
  e.omega0_rad = sfield(pg[8], 47, 32, -31) * kPi;
  e.omega_rad = sjoined(pg[8], 79, 27, pg[9], 42, 5, -31) * kPi;
  e.idot_radps = sfield(pg[9], 47, 14, -43) * kPi;
  place_bdt_times(e, h.wn, p1.sow_s, h.toc_s, reference_week);
  return e;
}

// BDS-SIS-ICD-B1C-1.0 6.2.3.2 (subframe 2 bit allocation, offsets 0-based)
// and 7.5, 7.6, 7.8 (scale factors).
std::optional<Ephemeris> bcnav1_ephemeris(int prn, const std::vector<std::uint32_t>& w, int reference_week,
                                          std::string& error) {
  const std::string who = "BeiDou B-CNAV1 C" + std::string(prn < 10 ? "0" : "") + std::to_string(prn);
  if (!word_count_ok(w, kBcnav1Subframe2Words, who, "subframe 2", error)) return std::nullopt;
  if (!nav_crc24q_ok(w, 576)) {
    error = who + ": subframe 2 CRC-24Q fails";
    return std::nullopt;
  }
  const auto raw = [&](int first, int n) { return nav_field(w.data(), w.size(), first, n); };
  Ephemeris e;
  e.system = 'C';
  e.prn = prn;
  e.message = NavMessage::kBdsCnav1;
  e.accuracy_m = -1.0;
  // WN 13, HOW 8, IODC 10, IODE 8.
  const int wn = static_cast<int>(raw(0, 13));
  const double how_s = static_cast<double>(raw(13, 8)) * 3600.0;
  e.iodc = static_cast<double>(raw(21, 10));
  e.iode = static_cast<double>(raw(31, 8));
  // Ephemeris I: toe 11 (300 s), SatType 2 (01 GEO, 10 IGSO, 11 MEO), then GPS CNAV's orbit block
  // (cnav_orbit_fields): Delta A 26 (2^-9 m), A dot 25 (2^-21 m/s), Delta n0 17 (2^-44 sc/s),
  // Delta n0 dot 23 (2^-57 sc/s^2), M0 33, e 33 (2^-34), omega 33 (2^-32 sc).
  e.toe_sow_s = static_cast<double>(raw(39, 11)) * 300.0;
  const int sat_type = static_cast<int>(raw(50, 2));
  const double a_ref_m = sat_type == 3 ? 27906100.0 : 42162200.0;
  cnav_orbit_fields(e, w, 52, a_ref_m);
  // Ephemeris II: Omega0 33, i0 33 (2^-32 sc), Omega dot 19, IDOT 15 (2^-44 sc/s), then CNAV's
  // harmonic corrections (cnav_harmonic_fields): Cis 16, Cic 16 (2^-30 rad), Crs 24, Crc 24 (2^-8 m),
  // Cus 21, Cuc 21 (2^-30 rad).
  e.omega0_rad = nav_signed(w, 242, 33, -32) * kPi;
  e.i0_rad = nav_signed(w, 275, 33, -32) * kPi;
  e.omega_dot_radps = nav_signed(w, 308, 19, -44) * kPi;
  e.idot_radps = nav_signed(w, 327, 15, -44) * kPi;
  cnav_harmonic_fields(e, w, 342);
  // Clock: toc 11 (300 s), a0 25 (2^-34 s), a1 22 (2^-50), a2 11 (2^-66); TGD_B2ap, ISC_B1Cd, TGD_B1Cp 12 bits, 2^-34
  // s.
  const double toc_s = static_cast<double>(raw(464, 11)) * 300.0;
  e.af0_s = nav_signed(w, 475, 25, -34);
  e.af1_sps = nav_signed(w, 500, 22, -50);
  e.af2_sps2 = nav_signed(w, 522, 11, -66);
  e.tgd2_s = nav_signed(w, 533, 12, -34);
  e.isc_s[kIscL1Ca] = nav_signed(w, 545, 12, -34);
  e.tgd_s = nav_signed(w, 557, 12, -34);
  place_bdt_times(e, wn, how_s, toc_s, reference_week);
  if (const char* why = broadcast_record_problem(e)) {
    error = who + " IODE " + std::to_string(static_cast<int>(e.iode)) + ": " + why;
    return std::nullopt;
  }
  return e;
}

std::optional<Ephemeris> BdsAssembler::add(const BdsSubframe& sf, std::string& error) {
  if (!sf.d2 && sf.frame_id == 1) {
    // 5.2.4.7: Klobuchar alpha 2^-30, 2^-27, 2^-24, 2^-24 s/semicircle^n; beta 2^11, 2^14, 2^16, 2^16 s/semicircle^n,
    // 8 bits each from bit 98.
    klobuchar_ = klobuchar_fields(sf.info.data(), sf.info.size(), 98);
  }
  Pending& p = pending_[sf.prn];
  if (!sf.d2 && sf.frame_id <= 3) {
    p.d1[sf.frame_id - 1] = sf;
  } else if (sf.d2 && sf.page >= 1) {
    p.d2[sf.page - 1] = sf;
  } else {
    return std::nullopt;
  }
  return complete(p, error);
}

std::optional<Ephemeris> BdsAssembler::complete(Pending& p, std::string& error) {
  Ephemeris e;
  if (p.d1[0] && p.d1[1] && p.d1[2]) {
    // One frame: subframes 1, 2, 3 at SOW, SOW + 6, SOW + 12.
    if (p.d1[1]->sow_s != p.d1[0]->sow_s + kD1SubframeStep_s || p.d1[2]->sow_s != p.d1[1]->sow_s + kD1SubframeStep_s)
      return std::nullopt;
    e = bds_d1_ephemeris(*p.d1[0], *p.d1[1], *p.d1[2], reference_week_);
  } else {
    std::array<BdsSubframe, 10> pages;
    for (std::size_t k = 0; k < 10; ++k) {
      if (k == 1) continue;  // page 2: ionosphere, not used
      if (!p.d2[k] || p.d2[k]->sow_s != p.d2[0]->sow_s + kD2FrameStep_s * static_cast<double>(k)) return std::nullopt;
      pages[k] = *p.d2[k];
    }
    e = bds_d2_ephemeris(pages, reference_week_);
  }
  if (e.iode == p.last_aode && e.toe_sow_s == p.last_toe_s) return std::nullopt;
  p.last_aode = e.iode;
  p.last_toe_s = e.toe_sow_s;
  if (const char* why = broadcast_record_problem(e)) {
    error = sat_name(e.prn) + (e.message == NavMessage::kBdsD2 ? " D2" : " D1") + " ephemeris AODE " +
            std::to_string(static_cast<int>(e.iode)) + ": " + why;
    return std::nullopt;
  }
  return e;
}

}  // namespace wns::gnss

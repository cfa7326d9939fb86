#include "wns/gnss/lnav.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

constexpr double kSemicircle_rad = 3.1415926535897932;  // IS-GPS-200 20.3.3.3.1: pi as the ICD gives it
constexpr std::uint32_t kPreamble = 0x8B;
constexpr int kPageIdIonosphere = 56;  // subframe 4 page 18 (20.3.3.5.1)

// A 24-bit mask with the listed source data bits d_k (k = 1..24, d1 at bit 23).
constexpr std::uint32_t mask_of(std::initializer_list<int> bits) {
  std::uint32_t m = 0;
  for (int k : bits) m |= 1u << (24 - k);
  return m;
}

// IS-GPS-200 Table 20-XIV: the data bits of each parity equation.
constexpr std::uint32_t kParityMasks[6] = {
    mask_of({1, 2, 3, 5, 6, 10, 11, 12, 13, 14, 17, 18, 20, 23}),     // D25 (with D29*)
    mask_of({2, 3, 4, 6, 7, 11, 12, 13, 14, 15, 18, 19, 21, 24}),     // D26 (with D30*)
    mask_of({1, 3, 4, 5, 7, 8, 12, 13, 14, 15, 16, 19, 20, 22}),      // D27 (with D29*)
    mask_of({2, 4, 5, 6, 8, 9, 13, 14, 15, 16, 17, 20, 21, 23}),      // D28 (with D30*)
    mask_of({1, 3, 5, 6, 7, 9, 10, 14, 15, 16, 17, 18, 21, 22, 24}),  // D29 (with D30*)
    mask_of({3, 5, 6, 8, 9, 10, 11, 13, 15, 19, 22, 23, 24}),         // D30 (with D29*)
};
constexpr bool kUsesD29Star[6] = {true, false, true, false, false, true};

int popcount_parity(std::uint32_t v) {
  int p = 0;
  while (v) {
    p ^= 1;
    v &= v - 1;
  }
  return p;
}

// Field access on the 24-bit source words: word w (1-based as in the ICD),
// data bits [first, first + n) counted from 1 inside the word.
std::uint32_t bits(const LnavSubframe& sf, int word, int first, int n) {
  return (sf.data[static_cast<std::size_t>(word - 1)] >> (24 - first - n + 1)) & ((1u << n) - 1u);
}
std::int64_t signed_of(std::uint64_t v, int n) {
  const std::uint64_t sign = std::uint64_t{1} << (n - 1);
  return static_cast<std::int64_t>(v ^ sign) - static_cast<std::int64_t>(sign);
}
// A field split as n1 MSBs at the end of one word and n2 LSBs starting another.
std::uint64_t joined(const LnavSubframe& sf, int w1, int f1, int n1, int w2, int f2, int n2) {
  return (static_cast<std::uint64_t>(bits(sf, w1, f1, n1)) << n2) | bits(sf, w2, f2, n2);
}

}  // namespace

std::uint32_t lnav_parity_bits(std::uint32_t word_30, int d29_star, int d30_star) {
  const std::uint32_t d = lnav_source_data(word_30, d30_star);
  std::uint32_t out = 0;
  for (int j = 0; j < 6; ++j) {
    const int star = kUsesD29Star[j] ? d29_star : d30_star;
    const int bit = star ^ popcount_parity(d & kParityMasks[j]);
    out |= static_cast<std::uint32_t>(bit) << (5 - j);
  }
  return out;
}

bool lnav_word_parity_ok(std::uint32_t word_30, int d29_star, int d30_star) {
  return lnav_parity_bits(word_30, d29_star, d30_star) == (word_30 & 0x3Fu);
}

std::uint32_t lnav_source_data(std::uint32_t word_30, int d30_star) {
  const std::uint32_t d = (word_30 >> 6) & 0xFFFFFFu;
  return d30_star ? (~d & 0xFFFFFFu) : d;
}

std::optional<LnavSubframe> check_lnav_subframe(int prn, const std::array<std::uint32_t, 10>& words_u32,
                                                std::string& error) {
  LnavSubframe sf;
  sf.prn = prn;
  for (std::size_t w = 0; w < 10; ++w) {
    const std::uint32_t word = words_u32[w] & 0x3FFFFFFFu;
    const int d29s = static_cast<int>((words_u32[w] >> 31) & 1u);
    const int d30s = static_cast<int>((words_u32[w] >> 30) & 1u);
    if (!lnav_word_parity_ok(word, d29s, d30s)) {
      error = "GPS LNAV G" + std::to_string(prn) + ": parity fails in word " + std::to_string(w + 1);
      return std::nullopt;
    }
    sf.data[w] = lnav_source_data(word, d30s);
  }
  if ((sf.data[0] >> 16) != kPreamble) {
    error = "GPS LNAV G" + std::to_string(prn) + ": TLM preamble is not 0x8B";
    return std::nullopt;
  }
  sf.subframe_id = static_cast<int>(bits(sf, 2, 20, 3));
  if (sf.subframe_id < 1 || sf.subframe_id > 5) {
    error = "GPS LNAV G" + std::to_string(prn) + ": HOW subframe id " + std::to_string(sf.subframe_id) + " not in 1-5";
    return std::nullopt;
  }
  sf.tow_next_s = 6.0 * bits(sf, 2, 1, 17);
  return sf;
}

double lnav_ura_m(int index) {
  static const double kUra_m[16] = {2.4,  3.4,   4.85,  6.85,  9.65,   13.65,  24.0,   48.0,
                                    96.0, 192.0, 384.0, 768.0, 1536.0, 3072.0, 6144.0, 6144.0};
  return (index >= 0 && index < 16) ? kUra_m[index] : 6144.0;
}

// IS-GPS-200 Tables 20-I (subframe 1) and 20-III (subframes 2 and 3): bit
// positions, sizes and scale factors.
Ephemeris lnav_ephemeris(const LnavSubframe& s1, const LnavSubframe& s2, const LnavSubframe& s3, int reference_week) {
  Ephemeris e;
  e.system = 'G';
  e.prn = s1.prn;
  // Subframe 1.
  const int wn10 = static_cast<int>(bits(s1, 3, 1, 10));
  int week = reference_week - ((reference_week - wn10) % 1024 + 1024) % 1024;  // same value mod 1024, at or below
  if (reference_week - week > 512) week += 1024;
  const int ura_index = static_cast<int>(bits(s1, 3, 13, 4));
  e.accuracy_m = lnav_ura_m(ura_index);
  e.health = static_cast<int>(bits(s1, 3, 17, 6));
  e.iodc = static_cast<double>(joined(s1, 3, 23, 2, 8, 1, 8));
  e.tgd_s = signed_of(bits(s1, 7, 17, 8), 8) * std::ldexp(1.0, -31);
  const double toc_s = bits(s1, 8, 9, 16) * 16.0;
  e.af2_sps2 = signed_of(bits(s1, 9, 1, 8), 8) * std::ldexp(1.0, -55);
  e.af1_sps = signed_of(bits(s1, 9, 9, 16), 16) * std::ldexp(1.0, -43);
  e.af0_s = signed_of(bits(s1, 10, 1, 22), 22) * std::ldexp(1.0, -31);
  // Subframe 2.
  e.iode = bits(s2, 3, 1, 8);
  e.crs_m = signed_of(bits(s2, 3, 9, 16), 16) * std::ldexp(1.0, -5);
  e.delta_n_radps = signed_of(bits(s2, 4, 1, 16), 16) * std::ldexp(1.0, -43) * kSemicircle_rad;
  e.m0_rad = signed_of(joined(s2, 4, 17, 8, 5, 1, 24), 32) * std::ldexp(1.0, -31) * kSemicircle_rad;
  e.cuc_rad = signed_of(bits(s2, 6, 1, 16), 16) * std::ldexp(1.0, -29);
  e.e = static_cast<double>(joined(s2, 6, 17, 8, 7, 1, 24)) * std::ldexp(1.0, -33);
  e.cus_rad = signed_of(bits(s2, 8, 1, 16), 16) * std::ldexp(1.0, -29);
  e.sqrt_a_sqrtm = static_cast<double>(joined(s2, 8, 17, 8, 9, 1, 24)) * std::ldexp(1.0, -19);
  e.toe_sow_s = bits(s2, 10, 1, 16) * 16.0;
  const bool fit_flag = bits(s2, 10, 17, 1) != 0;
  e.fit_interval_h = fit_flag ? 6.0 : 4.0;  // 20.3.4.4: 0 = 4 hours; 1 = more than 4 (6 h for the usual IODC)
  // Subframe 3.
  e.cic_rad = signed_of(bits(s3, 3, 1, 16), 16) * std::ldexp(1.0, -29);
  e.omega0_rad = signed_of(joined(s3, 3, 17, 8, 4, 1, 24), 32) * std::ldexp(1.0, -31) * kSemicircle_rad;
  e.cis_rad = signed_of(bits(s3, 5, 1, 16), 16) * std::ldexp(1.0, -29);
  e.i0_rad = signed_of(joined(s3, 5, 17, 8, 6, 1, 24), 32) * std::ldexp(1.0, -31) * kSemicircle_rad;
  e.crc_m = signed_of(bits(s3, 7, 1, 16), 16) * std::ldexp(1.0, -5);
  e.omega_rad = signed_of(joined(s3, 7, 17, 8, 8, 1, 24), 32) * std::ldexp(1.0, -31) * kSemicircle_rad;
  e.omega_dot_radps = signed_of(bits(s3, 9, 1, 24), 24) * std::ldexp(1.0, -43) * kSemicircle_rad;
  e.idot_radps = signed_of(bits(s3, 10, 9, 14), 14) * std::ldexp(1.0, -43) * kSemicircle_rad;

  // Times: the HOW of subframe 1 dates the transmission; the broadcast week
  // is that of the transmission, toe and toc are placed within half a week of it.
  e.transmission_sow_s = s1.tow_next_s - 6.0;
  e.week = week;
  const GpsTime tx{week, e.transmission_sow_s < 0.0 ? e.transmission_sow_s + kSecondsPerWeek_s : e.transmission_sow_s};
  e.toe = within_half_week_of(GpsTime{tx.week, e.toe_sow_s}, tx);
  e.toc = within_half_week_of(GpsTime{tx.week, toc_s}, tx);
  return e;
}

std::optional<Ephemeris> LnavAssembler::add(const LnavSubframe& sf) {
  if (sf.subframe_id == 4) {
    // Subframe 4 page 18: SV ID 56 in word 3 bits 3-8; alpha and beta in words 3-5.
    if (static_cast<int>(bits(sf, 3, 3, 6)) == kPageIdIonosphere) {
      klobuchar_.valid = true;
      klobuchar_.alpha = {signed_of(bits(sf, 3, 9, 8), 8) * std::ldexp(1.0, -30),
                          signed_of(bits(sf, 3, 17, 8), 8) * std::ldexp(1.0, -27),
                          signed_of(bits(sf, 4, 1, 8), 8) * std::ldexp(1.0, -24),
                          signed_of(bits(sf, 4, 9, 8), 8) * std::ldexp(1.0, -24)};
      klobuchar_.beta = {signed_of(bits(sf, 4, 17, 8), 8) * std::ldexp(1.0, 11),
                         signed_of(bits(sf, 5, 1, 8), 8) * std::ldexp(1.0, 14),
                         signed_of(bits(sf, 5, 9, 8), 8) * std::ldexp(1.0, 16),
                         signed_of(bits(sf, 5, 17, 8), 8) * std::ldexp(1.0, 16)};
    }
    return std::nullopt;
  }
  if (sf.subframe_id > 3) return std::nullopt;
  Pending& p = pending_[sf.prn];
  p.sf[sf.subframe_id - 1] = sf;
  if (!p.sf[0] || !p.sf[1] || !p.sf[2]) return std::nullopt;
  const std::uint32_t iodc_lsb = bits(*p.sf[0], 8, 1, 8);
  const std::uint32_t iode2 = bits(*p.sf[1], 3, 1, 8);
  const std::uint32_t iode3 = bits(*p.sf[2], 10, 1, 8);
  if (iodc_lsb != iode2 || iode2 != iode3) {
    // IS-GPS-200 20.3.4.4: a data set cut over; wait for the subframes of one issue.
    ++iode_mismatches_;
    return std::nullopt;
  }
  Ephemeris e = lnav_ephemeris(*p.sf[0], *p.sf[1], *p.sf[2], reference_week_);
  if (e.iode == p.last_iode && e.toe_sow_s == p.last_toe_s) return std::nullopt;
  p.last_iode = e.iode;
  p.last_toe_s = e.toe_sow_s;
  return e;
}

}  // namespace wns::gnss

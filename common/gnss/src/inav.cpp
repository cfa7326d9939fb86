#include "wns/gnss/inav.hpp"

#include "broadcast_fields.hpp"
#include "wns/nav/constants.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

constexpr double kPi = nav::kGnssIcdPi;  // semicircles to rad
constexpr int kGstWeekOffset = 1024;     // GST week 0 starts at GPS week 1024 (22 Aug 1999), OS SIS ICD 5.1.2
constexpr int kGstWeekModulus = 4096;    // 12-bit GST WN
constexpr std::size_t kPageWords = 8;    // u-blox RXM-SFRBX for Galileo I/NAV (F9 interface description)
constexpr int kPartBits = 128;           // one page part: 120 bits + 8 bits of padding
constexpr int kEvenCrcBits = 114;        // even part bits covered by the CRC (even/odd, page type, 112 data)
constexpr int kOddCrcBits = 82;   // odd part bits covered by the CRC (even/odd, page type, 16 data, 64 reserved 1)
constexpr int kOddCrcStart = 82;  // CRC position in the odd part (4.3.2.1: after reserved 1)

// Bit k (0-based, MSB of word 0 first) of the 256-bit page.
int page_bit(const std::vector<std::uint32_t>& w, int k) {
  return static_cast<int>((w[static_cast<std::size_t>(k / 32)] >> (31 - k % 32)) & 1u);
}
std::uint32_t page_bits(const std::vector<std::uint32_t>& w, int first, int n) {
  std::uint32_t v = 0;
  for (int k = 0; k < n; ++k) v = (v << 1) | static_cast<std::uint32_t>(page_bit(w, first + k));
  return v;
}
std::int64_t signed_of(std::uint64_t v, int n) {
  const std::uint64_t sign = std::uint64_t{1} << (n - 1);
  return static_cast<std::int64_t>(v ^ sign) - static_cast<std::int64_t>(sign);
}
double s(const InavWord& w, int first, int n, int scale_exp) {
  return static_cast<double>(signed_of(inav_bits(w, first, n), n)) * std::ldexp(1.0, scale_exp);
}
double u(const InavWord& w, int first, int n, int scale_exp) {
  return static_cast<double>(inav_bits(w, first, n)) * std::ldexp(1.0, scale_exp);
}
int iodnav_of(const InavWord& w) { return static_cast<int>(inav_bits(w, 6, 10)); }
double toe_of(const InavWord& w1) { return inav_bits(w1, 16, 14) * 60.0; }

std::string sat_name(int prn) { return "Galileo I/NAV E" + std::string(prn < 10 ? "0" : "") + std::to_string(prn); }

}  // namespace

std::uint32_t crc24q(const std::vector<std::uint8_t>& bits) {
  constexpr std::uint32_t kPoly = 0x1864CFBu;  // g(X) = (1 + X) p(X), OS SIS ICD 4.3.2.1 (the RTCM CRC-24Q)
  std::uint32_t crc = 0;
  for (std::uint8_t b : bits) {
    crc ^= static_cast<std::uint32_t>(b & 1u) << 23;
    crc <<= 1;
    if (crc & 0x1000000u) crc ^= kPoly;
  }
  return crc & 0xFFFFFFu;
}

std::uint32_t inav_bits(const InavWord& w, int first, int n) {
  std::uint32_t v = 0;
  for (int k = first; k < first + n; ++k) {
    v = (v << 1) | ((w.data[static_cast<std::size_t>(k / 32)] >> (31 - k % 32)) & 1u);
  }
  return v;
}

std::optional<InavWord> check_inav_page(int prn, int signal_id, const std::vector<std::uint32_t>& words,
                                        std::string& error) {
  const std::string who = sat_name(prn) + " (sigId " + std::to_string(signal_id) + ")";
  if (!word_count_ok(words, kPageWords, who, "an I/NAV page", error)) return std::nullopt;
  // 4.3.2.1: even/odd bit first, then the page type bit, in each part.
  const int even_bit = page_bit(words, 0);
  const int odd_bit = page_bit(words, kPartBits);
  if (even_bit != 0 || odd_bit != 1) {
    error = who + ": page parts out of order (even/odd bits " + std::to_string(even_bit) + std::to_string(odd_bit) +
            ", expected 01)";
    return std::nullopt;
  }
  const int type_even = page_bit(words, 1);
  const int type_odd = page_bit(words, kPartBits + 1);
  if (type_even != 0 || type_odd != 0) {
    // 4.3.2.2: an alert page (page type 1) carries integrity data, no word.
    error = who + ": alert page (page type bits " + std::to_string(type_even) + std::to_string(type_odd) +
            "), not a nominal page";
    return std::nullopt;
  }
  // 4.3.2.1: CRC-24Q over the even part's 114 bits and the odd part's first 82 bits.
  std::vector<std::uint8_t> crc_bits;
  crc_bits.reserve(kEvenCrcBits + kOddCrcBits);
  for (int k = 0; k < kEvenCrcBits; ++k) crc_bits.push_back(static_cast<std::uint8_t>(page_bit(words, k)));
  for (int k = 0; k < kOddCrcBits; ++k) crc_bits.push_back(static_cast<std::uint8_t>(page_bit(words, kPartBits + k)));
  const std::uint32_t crc = crc24q(crc_bits);
  const std::uint32_t sent = page_bits(words, kPartBits + kOddCrcStart, 24);
  if (crc != sent) {
    error = who + ": CRC-24Q fails";
    return std::nullopt;
  }
  InavWord w;
  w.prn = prn;
  w.signal_id = signal_id;
  // The word: even part data bits 2-113 (112 bits), then odd part data bits 2-17 (16 bits).
  for (int k = 0; k < 128; ++k) {
    const int b = k < 112 ? page_bit(words, 2 + k) : page_bit(words, kPartBits + 2 + (k - 112));
    w.data[static_cast<std::size_t>(k / 32)] |= static_cast<std::uint32_t>(b) << (31 - k % 32);
  }
  w.word_type = static_cast<int>(inav_bits(w, 0, 6));
  if (w.word_type == 4) {
    const int svid = static_cast<int>(inav_bits(w, 16, 6));
    if (svid != prn) {
      error = who + ": word type 4 carries SVID " + std::to_string(svid) + ", not the satellite's";
      return std::nullopt;
    }
  }
  return w;
}

double inav_sisa_m(int index) {
  // 5.1.12: 0-49: 0.01 m steps from 0; 50-74: 0.02 m from 0.5 m; 75-99: 0.04 m from 1 m;
  // 100-125: 0.16 m from 2 m; 126-254 spare; 255 NAPA.
  if (index < 0) return -1.0;
  if (index <= 49) return index * 0.01;
  if (index <= 74) return 0.5 + (index - 50) * 0.02;
  if (index <= 99) return 1.0 + (index - 75) * 0.04;
  if (index <= 125) return 2.0 + (index - 100) * 0.16;
  return -1.0;
}

// Bit allocations of OS SIS ICD 4.3.5 (word types 1-5), offsets 0-based from
// the start of the 128-bit word; scale factors of 5.1.1 Table 60
// (ephemeris), 5.1.3 (clock correction), 5.1.5 (BGD), 5.1.6 (ionosphere),
// 5.1.9.3 (signal health and data validity), 5.1.2 (GST).
Ephemeris inav_ephemeris(const InavWord& w1, const InavWord& w2, const InavWord& w3, const InavWord& w4,
                         const InavWord& w5, int reference_week) {
  Ephemeris e;
  e.system = 'E';
  e.prn = w1.prn;
  // Word type 1: IODnav 10, toe 14 (60 s), M0 32, e 32, sqrt(A) 32, reserved 2.
  e.iode = iodnav_of(w1);
  e.toe_sow_s = toe_of(w1);
  e.m0_rad = s(w1, 30, 32, -31) * kPi;
  e.e = u(w1, 62, 32, -33);
  e.sqrt_a_sqrtm = u(w1, 94, 32, -19);
  // Word type 2: IODnav 10, Omega0 32, i0 32, omega 32, IDOT 14, reserved 2.
  e.omega0_rad = s(w2, 16, 32, -31) * kPi;
  e.i0_rad = s(w2, 48, 32, -31) * kPi;
  e.omega_rad = s(w2, 80, 32, -31) * kPi;
  e.idot_radps = s(w2, 112, 14, -43) * kPi;
  // Word type 3: IODnav 10, Omega dot 24, delta n 16, Cuc 16, Cus 16, Crc 16, Crs 16, SISA(E1,E5b) 8.
  e.omega_dot_radps = s(w3, 16, 24, -43) * kPi;
  e.delta_n_radps = s(w3, 40, 16, -43) * kPi;
  e.cuc_rad = s(w3, 56, 16, -29);
  e.cus_rad = s(w3, 72, 16, -29);
  e.crc_m = s(w3, 88, 16, -5);
  e.crs_m = s(w3, 104, 16, -5);
  e.accuracy_m = inav_sisa_m(static_cast<int>(inav_bits(w3, 120, 8)));
  // Word type 4: IODnav 10, SVID 6, Cic 16, Cis 16, toc 14 (60 s), af0 31, af1 21, af2 6, spare 2.
  e.cic_rad = s(w4, 22, 16, -29);
  e.cis_rad = s(w4, 38, 16, -29);
  const double toc_s = inav_bits(w4, 54, 14) * 60.0;
  e.af0_s = s(w4, 68, 31, -34);
  e.af1_sps = s(w4, 99, 21, -46);
  e.af2_sps2 = s(w4, 120, 6, -59);
  // Word type 5: ai0 11, ai1 11, ai2 14, region flags 5, BGD(E1,E5a) 10, BGD(E1,E5b) 10,
  // E5b HS 2, E1-B HS 2, E5b DVS 1, E1-B DVS 1, WN 12, TOW 20, spare 23.
  e.tgd_s = s(w5, 47, 10, -32);
  e.tgd2_s = s(w5, 57, 10, -32);
  const int e5b_hs = static_cast<int>(inav_bits(w5, 67, 2));
  const int e1b_hs = static_cast<int>(inav_bits(w5, 69, 2));
  const int e5b_dvs = static_cast<int>(inav_bits(w5, 71, 1));
  const int e1b_dvs = static_cast<int>(inav_bits(w5, 72, 1));
  // RINEX 3.04 Table A8 health bit field: bit 0 E1-B DVS, bits 1-2 E1-B HS, bit 6 E5b DVS, bits 7-8 E5b HS.
  e.health = e1b_dvs | (e1b_hs << 1) | (e5b_dvs << 6) | (e5b_hs << 7);
  const int wn_gst = static_cast<int>(inav_bits(w5, 73, 12));
  e.transmission_sow_s = inav_bits(w5, 85, 20);

  // Data sources (RINEX 3.04 Table A8): the I/NAV components that delivered
  // the words, and bit 9: af0-af2, toc and SISA are those of the E5b,E1 pair.
  e.data_sources = 1 << 9;
  for (const InavWord* w : {&w1, &w2, &w3, &w4, &w5}) e.data_sources |= w->signal_id == kSigIdGalE5bI ? 1 << 2 : 1 << 0;

  // GST week to the GPS week count: + 1024, and the 4096-week roll-over
  // resolved to the one nearest the reference week.
  const int week = resolve_week(wn_gst + kGstWeekOffset, kGstWeekModulus, reference_week);
  // GST is steered to GPS time: time of week as broadcast, no offset (as RINEX
  // records are read). toe and toc are placed within half a week of the
  // transmission time; the record's week is that of toe ("GAL week to go with toe").
  place_in_transmission_week(e, week, toc_s);
  return e;
}

std::optional<Ephemeris> InavAssembler::add(const InavWord& w) {
  if (w.word_type == 5) {
    // 5.1.6: ai0 11 bits unsigned 2^-2 sfu, ai1 11 bits signed 2^-8 sfu/deg, ai2 14 bits signed 2^-15 sfu/deg^2.
    nequick_.valid = true;
    nequick_.ai = {u(w, 6, 11, -2), s(w, 17, 11, -8), s(w, 28, 14, -15)};
  }
  if (w.word_type < 1 || w.word_type > 5) return std::nullopt;
  Pending& p = pending_[w.prn];
  p.w[w.word_type - 1] = w;
  for (const auto& x : p.w) {
    if (!x) return std::nullopt;
  }
  const int iod = iodnav_of(*p.w[0]);
  if (iodnav_of(*p.w[1]) != iod || iodnav_of(*p.w[2]) != iod || iodnav_of(*p.w[3]) != iod) {
    // 5.1.10 (IODnav): words 1-4 of different issues; wait for one issue.
    if (w.word_type <= 4) ++iodnav_mismatches_;
    return std::nullopt;
  }
  if (iod == p.last_iodnav && toe_of(*p.w[0]) == p.last_toe_s) return std::nullopt;
  Ephemeris e = inav_ephemeris(*p.w[0], *p.w[1], *p.w[2], *p.w[3], *p.w[4], reference_week_);
  p.last_iodnav = e.iode;
  p.last_toe_s = e.toe_sow_s;
  return e;
}

}  // namespace wns::gnss

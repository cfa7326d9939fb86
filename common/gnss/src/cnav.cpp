#include "wns/gnss/cnav.hpp"

#include "broadcast_fields.hpp"
#include "wns/gnss/nav_bits.hpp"
#include "wns/nav/constants.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

constexpr double kPi = nav::kGnssIcdPi;  // semicircles to rad
constexpr std::size_t kWords = 10;
constexpr int kCrcCoveredBits = 276;  // 30.3.5: bits 1-276, parity 277-300
constexpr std::uint64_t kPreamble = 0x8B;
constexpr double kAref_m = 26559710.0;         // 30.3.3.1.3
constexpr double kOmegaDotRef_scps = -2.6e-9;  // semicircles/s, 30.3.3.1.3
constexpr int kGpsWeekModulus = 8192;          // 13-bit WN
constexpr std::int64_t kNotAvailable = -4096;  // 13-bit TGD/ISC 1000000000000b: not available (30.3.3.3.1.1)

std::string sat_name(int prn) { return "GPS CNAV G" + std::string(prn < 10 ? "0" : "") + std::to_string(prn); }

// ICD bit numbers (1-based) to offsets in the message.
double s(const CnavMessage& m, int icd_bit, int n, int scale_exp) {
  return nav_signed(m.bits, icd_bit - 1, n, scale_exp);
}
std::uint64_t raw(const CnavMessage& m, int icd_bit, int n) {
  return nav_field(m.bits.data(), m.bits.size(), icd_bit - 1, n);
}
// toe: type 10 bits 71-81, type 11 bits 39-49 (300 s).
double toe_of(const CnavMessage& m) { return static_cast<double>(raw(m, m.type == 10 ? 71 : 39, 11)) * 300.0; }
double toc_of(const CnavMessage& m) { return static_cast<double>(raw(m, 61, 11)) * 300.0; }  // types 30-37

// A 13-bit group delay field of type 30, 2^-35 s; 0 when "not available".
double group_delay_s(const CnavMessage& m, int icd_bit) {
  const std::int64_t v = nav_signed_field(m.bits.data(), m.bits.size(), icd_bit - 1, 13);
  return v == kNotAvailable ? 0.0 : std::ldexp(static_cast<double>(v), -35);
}

}  // namespace

std::optional<CnavMessage> check_cnav_message(int prn, int signal_id, const std::vector<std::uint32_t>& words,
                                              std::string& error) {
  const std::string who = sat_name(prn) + " (sigId " + std::to_string(signal_id) + ")";
  if (!word_count_ok(words, kWords, who, "a CNAV message", error)) return std::nullopt;
  CnavMessage m;
  m.prn = prn;
  m.signal_id = signal_id;
  m.bits = words;
  if (raw(m, 1, 8) != kPreamble) {
    error = who + ": no preamble";
    return std::nullopt;
  }
  if (!nav_crc24q_ok(words, kCrcCoveredBits)) {
    error = who + ": CRC-24Q fails";
    return std::nullopt;
  }
  const int prn_field = static_cast<int>(raw(m, 9, 6));
  if (prn_field != prn) {
    error = who + ": message of PRN " + std::to_string(prn_field) + ", not the satellite's";
    return std::nullopt;
  }
  m.type = static_cast<int>(raw(m, 15, 6));
  const double tow_s = static_cast<double>(raw(m, 21, 17)) * 6.0;
  const double length_s = signal_id == kSigIdGpsL5I || signal_id == kSigIdGpsL5Q ? 6.0 : 12.0;
  if (tow_s >= kSecondsPerWeek_s) {
    error = who + ": TOW count " + std::to_string(static_cast<long>(tow_s)) + " s is not a time of week";
    return std::nullopt;
  }
  m.transmission_sow_s = tow_s >= length_s ? tow_s - length_s : tow_s - length_s + kSecondsPerWeek_s;
  return m;
}

double cnav_ura_m(int index) {
  if (index <= -16 || index >= 15) return -1.0;
  return index <= 6 ? std::pow(2.0, 1.0 + index / 2.0) : std::pow(2.0, index - 2.0);
}

// Bit numbers and scale factors: IS-GPS-200 Figures 30-1 (type 10), 30-2
// (type 11), 30-3 (type 30), Tables 30-I, 30-III, 30-IV.
Ephemeris cnav_ephemeris(const CnavMessage& m10, const CnavMessage& m11, const CnavMessage& clock,
                         const CnavMessage& m30, int reference_week) {
  Ephemeris e;
  e.system = 'G';
  e.prn = m10.prn;
  e.message = NavMessage::kGpsCnav;
  // Type 10: WN 13 (39), health 3 (52), top 11, URA_ED 5 (66), toe 11 (71), then the orbit block
  // (cnav_orbit_fields): Delta A 26 (82, 2^-9 m), A dot 25 (108, 2^-21 m/s), Delta n0 17 (133, 2^-44 sc/s),
  // Delta n0 dot 23 (150, 2^-57 sc/s^2), M0 33 (173, 2^-32 sc), e 33 (206, 2^-34), omega 33 (239, 2^-32 sc).
  const int wn = static_cast<int>(raw(m10, 39, 13));
  e.health = static_cast<int>(raw(m10, 52, 3));
  e.accuracy_m = cnav_ura_m(static_cast<int>(nav_sign_extend(raw(m10, 66, 5), 5)));
  e.toe_sow_s = toe_of(m10);
  cnav_orbit_fields(e, m10.bits, 82 - 1, kAref_m);
  // Type 11: toe 11 (39), Omega0 33 (50), i0 33 (83), Delta Omega dot 17 (116, 2^-44 sc/s),
  // i0 dot 15 (133, 2^-44 sc/s), then the harmonic corrections (cnav_harmonic_fields): Cis 16 (148),
  // Cic 16 (164) 2^-30 rad, Crs 24 (180), Crc 24 (204) 2^-8 m, Cus 21 (228), Cuc 21 (249) 2^-30 rad.
  e.omega0_rad = s(m11, 50, 33, -32) * kPi;
  e.i0_rad = s(m11, 83, 33, -32) * kPi;
  e.omega_dot_radps = (kOmegaDotRef_scps + s(m11, 116, 17, -44)) * kPi;
  e.idot_radps = s(m11, 133, 15, -44) * kPi;
  cnav_harmonic_fields(e, m11.bits, 148 - 1);
  // Clock (types 30-37): toc 11 (61, 300 s), af0 26 (72, 2^-35 s), af1 20 (98, 2^-48), af2 10 (118, 2^-60).
  const double toc_s = toc_of(clock);
  e.af0_s = s(clock, 72, 26, -35);
  e.af1_sps = s(clock, 98, 20, -48);
  e.af2_sps2 = s(clock, 118, 10, -60);
  // Type 30: TGD (128), ISC L1C/A (141), L2C (154), L5I5 (167), L5Q5 (180), 13 bits each, 2^-35 s.
  e.tgd_s = group_delay_s(m30, 128);
  e.isc_s[kIscL1Ca] = group_delay_s(m30, 141);
  e.isc_s[kIscL2C] = group_delay_s(m30, 154);
  e.isc_s[kIscL5I5] = group_delay_s(m30, 167);
  e.isc_s[kIscL5Q5] = group_delay_s(m30, 180);
  // Times: the week of message 10's transmission; toe, toc within half a week of it.
  e.transmission_sow_s = m10.transmission_sow_s;
  place_in_transmission_week(e, resolve_week(wn, kGpsWeekModulus, reference_week), toc_s);
  return e;
}

std::optional<Ephemeris> CnavAssembler::add(const CnavMessage& m, std::string& error) {
  Pending& p = pending_[m.prn];
  if (m.type == 10) {
    p.m10 = m;
  } else if (m.type == 11) {
    p.m11 = m;
  } else if (m.type >= 30 && m.type <= 37) {
    p.clock = m;
    if (m.type == 30) {
      p.m30 = m;
      // Type 30 (Figure 30-3): alpha 2^-30, 2^-27, 2^-24, 2^-24; beta 2^11, 2^14, 2^16, 2^16, 8 bits each from bit 193.
      klobuchar_ = klobuchar_fields(m.bits.data(), m.bits.size(), 193 - 1);
    }
  } else {
    return std::nullopt;
  }
  if (!p.m10 || !p.m11 || !p.clock || !p.m30) return std::nullopt;
  const double toe_s = toe_of(*p.m10);
  if (toe_of(*p.m11) != toe_s || toc_of(*p.clock) != toe_s || toe_s == p.last_toe_s) return std::nullopt;
  p.last_toe_s = toe_s;
  Ephemeris e = cnav_ephemeris(*p.m10, *p.m11, *p.clock, *p.m30, reference_week_);
  if (const char* why = broadcast_record_problem(e)) {
    error = sat_name(e.prn) + " ephemeris toe " + std::to_string(static_cast<long>(toe_s)) + ": " + why;
    return std::nullopt;
  }
  return e;
}

}  // namespace wns::gnss

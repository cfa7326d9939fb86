#include "wns/gnss/fnav.hpp"

#include "broadcast_fields.hpp"
#include "wns/gnss/nav_bits.hpp"
#include "wns/nav/constants.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

constexpr double kPi = nav::kGnssIcdPi;  // semicircles to rad
constexpr std::size_t kWords = 8;
constexpr int kCrcCoveredBits = 214;   // page type 6 + data 208 (4.2.2.1)
constexpr int kGstWeekOffset = 1024;   // GST week 0 = GPS week 1024 (5.1.2)
constexpr int kGstWeekModulus = 4096;  // 12-bit WN

std::string sat_name(int prn) { return "Galileo F/NAV E" + std::string(prn < 10 ? "0" : "") + std::to_string(prn); }

// Offsets 0-based from the first bit of the page type.
double u(const FnavPage& p, int first, int n, int scale_exp) { return nav_unsigned(p.bits, first, n, scale_exp); }
double s(const FnavPage& p, int first, int n, int scale_exp) { return nav_signed(p.bits, first, n, scale_exp); }
int raw(const FnavPage& p, int first, int n) {
  return static_cast<int>(nav_field(p.bits.data(), p.bits.size(), first, n));
}
int iodnav_of(const FnavPage& p) { return raw(p, p.page_type == 1 ? 12 : 6, 10); }
double toe_of(const FnavPage& p3) { return raw(p3, 160, 14) * 60.0; }

}  // namespace

std::optional<FnavPage> check_fnav_page(int prn, const std::vector<std::uint32_t>& words, std::string& error) {
  const std::string who = sat_name(prn);
  if (!word_count_ok(words, kWords, who, "an F/NAV page", error)) return std::nullopt;
  FnavPage p;
  p.prn = prn;
  p.bits = words;
  if (!nav_crc24q_ok(words, kCrcCoveredBits)) {
    error = who + ": CRC-24Q fails";
    return std::nullopt;
  }
  p.page_type = raw(p, 0, 6);
  if (p.page_type < 1 || p.page_type > 6) {
    error = who + ": page type " + std::to_string(p.page_type) + " is not one of 1-6";
    return std::nullopt;
  }
  if (p.page_type == 1 && raw(p, 6, 6) != prn) {
    error = who + ": page type 1 carries SVID " + std::to_string(raw(p, 6, 6)) + ", not the satellite's";
    return std::nullopt;
  }
  return p;
}

// Bit allocation of OS SIS ICD 4.2.2.2 (offsets from the page type's first
// bit), scale factors of 5.1.1 (Table 60), 5.1.3, 5.1.5, 5.1.6, 5.1.9.3, 5.1.12.
Ephemeris fnav_ephemeris(const FnavPage& p1, const FnavPage& p2, const FnavPage& p3, const FnavPage& p4,
                         int reference_week) {
  Ephemeris e;
  e.system = 'E';
  e.prn = p1.prn;
  e.message = NavMessage::kGalFnav;
  e.data_sources = 0x102;  // RINEX 3.04 Table A8: F/NAV E5a-I, af0-af2 for E5a,E1
  // Page type 1: SVID 6 (6), IODnav 10 (12), toc 14 (22, 60 s), af0 31 (36, 2^-34), af1 21 (67, 2^-46),
  // af2 6 (88, 2^-59), SISA 8 (94), ai0 11, ai1 11, ai2 14 (102), region 5, BGD(E1,E5a) 10 (143, 2^-32),
  // E5a HS 2 (153), WN 12 (155), TOW 20 (167), E5a DVS 1 (187).
  e.iode = iodnav_of(p1);
  const double toc_s = raw(p1, 22, 14) * 60.0;
  e.af0_s = s(p1, 36, 31, -34);
  e.af1_sps = s(p1, 67, 21, -46);
  e.af2_sps2 = s(p1, 88, 6, -59);
  e.accuracy_m = inav_sisa_m(raw(p1, 94, 8));
  e.tgd_s = s(p1, 143, 10, -32);
  const int e5a_hs = raw(p1, 153, 2);
  const int wn_gst = raw(p1, 155, 12);
  e.transmission_sow_s = raw(p1, 167, 20);
  const int e5a_dvs = raw(p1, 187, 1);
  e.health = (e5a_dvs << 3) | (e5a_hs << 4);  // RINEX 3.04 Table A8
  // Page type 2: IODnav 10 (6), M0 32 (16), Omega dot 24 (48), e 32 (72), sqrt(A) 32 (104), Omega0 32 (136), IDOT 14
  // (168).
  e.m0_rad = s(p2, 16, 32, -31) * kPi;
  e.omega_dot_radps = s(p2, 48, 24, -43) * kPi;
  e.e = u(p2, 72, 32, -33);
  e.sqrt_a_sqrtm = u(p2, 104, 32, -19);
  e.omega0_rad = s(p2, 136, 32, -31) * kPi;
  e.idot_radps = s(p2, 168, 14, -43) * kPi;
  // Page type 3: IODnav 10 (6), i0 32 (16), omega 32 (48), delta n 16 (80), Cuc 16 (96), Cus 16 (112),
  // Crc 16 (128), Crs 16 (144), toe 14 (160, 60 s).
  e.i0_rad = s(p3, 16, 32, -31) * kPi;
  e.omega_rad = s(p3, 48, 32, -31) * kPi;
  e.delta_n_radps = s(p3, 80, 16, -43) * kPi;
  e.cuc_rad = s(p3, 96, 16, -29);
  e.cus_rad = s(p3, 112, 16, -29);
  e.crc_m = s(p3, 128, 16, -5);
  e.crs_m = s(p3, 144, 16, -5);
  e.toe_sow_s = toe_of(p3);
  // Page type 4: IODnav 10 (6), Cic 16 (16), Cis 16 (32).
  e.cic_rad = s(p4, 16, 16, -29);
  e.cis_rad = s(p4, 32, 16, -29);
  // Week: GST + 1024, the 4096-week roll-over nearest the reference; toe and
  // toc within half a week of the transmission (as inav_ephemeris).
  const int week = resolve_week(wn_gst, kGstWeekModulus, reference_week > 0 ? reference_week - kGstWeekOffset : 0) +
                   kGstWeekOffset;
  place_in_transmission_week(e, week, toc_s);
  return e;
}

std::optional<Ephemeris> FnavAssembler::add(const FnavPage& page, std::string& error) {
  if (page.page_type == 1) {
    // 5.1.6: ai0 11 bits unsigned 2^-2 sfu, ai1 11 bits signed 2^-8 sfu/deg, ai2 14 bits signed 2^-15 sfu/deg^2.
    nequick_.valid = true;
    nequick_.ai = {u(page, 102, 11, -2), s(page, 113, 11, -8), s(page, 124, 14, -15)};
  }
  if (page.page_type > 4) return std::nullopt;
  Pending& p = pending_[page.prn];
  p.p[page.page_type - 1] = page;
  for (const auto& x : p.p) {
    if (!x) return std::nullopt;
  }
  const int iod = iodnav_of(*p.p[0]);
  if (iodnav_of(*p.p[1]) != iod || iodnav_of(*p.p[2]) != iod || iodnav_of(*p.p[3]) != iod) return std::nullopt;
  if (iod == p.last_iodnav && toe_of(*p.p[2]) == p.last_toe_s) return std::nullopt;
  Ephemeris e = fnav_ephemeris(*p.p[0], *p.p[1], *p.p[2], *p.p[3], reference_week_);
  p.last_iodnav = e.iode;
  p.last_toe_s = e.toe_sow_s;
  if (const char* why = broadcast_record_problem(e)) {
    error = sat_name(e.prn) + " ephemeris IODnav " + std::to_string(iod) + ": " + why;
    return std::nullopt;
  }
  return e;
}

}  // namespace wns::gnss

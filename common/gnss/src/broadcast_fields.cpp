#include "broadcast_fields.hpp"

#include "wns/gnss/nav_bits.hpp"
#include "wns/nav/constants.hpp"

#include <cmath>

namespace wns::gnss {

namespace {

constexpr double kPi = nav::kGnssIcdPi;  // semicircles to rad

}  // namespace

bool word_count_ok(const std::vector<std::uint32_t>& words, std::size_t expected, const std::string& who,
                   const char* what, std::string& error) {
  if (words.size() == expected) return true;
  error = who + ": " + std::to_string(words.size()) + " words, " + what + " has " + std::to_string(expected);
  return false;
}

KlobucharParameters klobuchar_fields(const std::uint32_t* words, std::size_t n_words, int first) {
  const auto field = [&](int k, int scale_exp) {
    return std::ldexp(static_cast<double>(nav_signed_field(words, n_words, first + 8 * k, 8)), scale_exp);
  };
  KlobucharParameters k;
  k.valid = true;
  k.alpha = {field(0, -30), field(1, -27), field(2, -24), field(3, -24)};
  k.beta = {field(4, 11), field(5, 14), field(6, 16), field(7, 16)};
  return k;
}

void cnav_orbit_fields(Ephemeris& e, const std::vector<std::uint32_t>& words, int first, double a_ref_m) {
  // A = A_ref + Delta A.
  e.sqrt_a_sqrtm = std::sqrt(a_ref_m + nav_signed(words, first, 26, -9));
  e.a_dot_mps = nav_signed(words, first + 26, 25, -21);
  e.delta_n_radps = nav_signed(words, first + 51, 17, -44) * kPi;
  e.delta_n_dot_radps2 = nav_signed(words, first + 68, 23, -57) * kPi;
  e.m0_rad = nav_signed(words, first + 91, 33, -32) * kPi;
  e.e = nav_unsigned(words, first + 124, 33, -34);
  e.omega_rad = nav_signed(words, first + 157, 33, -32) * kPi;
}

void cnav_harmonic_fields(Ephemeris& e, const std::vector<std::uint32_t>& words, int first) {
  e.cis_rad = nav_signed(words, first, 16, -30);
  e.cic_rad = nav_signed(words, first + 16, 16, -30);
  e.crs_m = nav_signed(words, first + 32, 24, -8);
  e.crc_m = nav_signed(words, first + 56, 24, -8);
  e.cus_rad = nav_signed(words, first + 80, 21, -30);
  e.cuc_rad = nav_signed(words, first + 101, 21, -30);
}

void place_in_transmission_week(Ephemeris& e, int week, double toc_s) {
  const GpsTime tx{week, e.transmission_sow_s};
  e.toe = within_half_week_of(GpsTime{week, e.toe_sow_s}, tx);
  e.toc = within_half_week_of(GpsTime{week, toc_s}, tx);
  e.week = e.toe.week;
}

}  // namespace wns::gnss

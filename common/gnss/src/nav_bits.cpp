#include "wns/gnss/nav_bits.hpp"

#include "wns/gnss/inav.hpp"

#include <cmath>

namespace wns::gnss {

std::uint64_t nav_field(const std::uint32_t* words, std::size_t n_words, int first, int n) {
  if (first < 0 || n < 1 || n > 64 || static_cast<std::size_t>(first + n) > 32 * n_words) return 0;
  std::uint64_t v = 0;
  for (int k = first; k < first + n; ++k) {
    v = (v << 1) | ((words[static_cast<std::size_t>(k / 32)] >> (31 - k % 32)) & 1u);
  }
  return v;
}

std::int64_t nav_sign_extend(std::uint64_t v, int n) {
  if (n >= 64) return static_cast<std::int64_t>(v);
  const std::uint64_t sign = std::uint64_t{1} << (n - 1);
  const std::uint64_t low = v & ((sign << 1) - 1);
  return static_cast<std::int64_t>(low ^ sign) - static_cast<std::int64_t>(sign);
}

std::int64_t nav_signed_field(const std::uint32_t* words, std::size_t n_words, int first, int n) {
  return nav_sign_extend(nav_field(words, n_words, first, n), n);
}

double nav_unsigned(const std::vector<std::uint32_t>& words, int first, int n, int scale_exp) {
  return std::ldexp(static_cast<double>(nav_field(words.data(), words.size(), first, n)), scale_exp);
}

double nav_signed(const std::vector<std::uint32_t>& words, int first, int n, int scale_exp) {
  return std::ldexp(static_cast<double>(nav_signed_field(words.data(), words.size(), first, n)), scale_exp);
}

bool nav_crc24q_ok(const std::vector<std::uint32_t>& words, int covered_bits) {
  if (covered_bits < 0 || static_cast<std::size_t>(covered_bits + 24) > 32 * words.size()) return false;
  std::vector<std::uint8_t> bits(static_cast<std::size_t>(covered_bits));
  for (int k = 0; k < covered_bits; ++k)
    bits[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(nav_field(words.data(), words.size(), k, 1));
  return crc24q(bits) == nav_field(words.data(), words.size(), covered_bits, 24);
}

}  // namespace wns::gnss

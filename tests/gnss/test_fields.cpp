// The fixed-width field readers: parse_real's fixed-point path gives the same double as std::from_chars.
#include "wns/gnss/fields.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <random>
#include <string>

namespace {

double from_chars_value(const std::string& s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(ec, std::errc()) << s;
  EXPECT_EQ(end, s.data() + s.size()) << s;
  return v;
}

TEST(Fields, FixedPointFieldsGiveTheSameDoubleAsFromChars) {
  std::mt19937_64 rng(20261225);
  std::uniform_int_distribution<int> decimals(0, 6);
  std::uniform_int_distribution<int> sign(0, 1);
  std::uniform_int_distribution<std::int64_t> integer(0, 999999999);
  for (int k = 0; k < 100000; ++k) {
    const int d = decimals(rng);
    std::int64_t frac_max = 1;
    for (int q = 0; q < d; ++q) frac_max *= 10;
    std::uniform_int_distribution<std::int64_t> fraction(0, frac_max - 1);
    char buf[64];
    if (d == 0) {
      std::snprintf(buf, sizeof buf, "%s%lld", sign(rng) ? "-" : "", static_cast<long long>(integer(rng)));
    } else {
      std::snprintf(buf, sizeof buf, "%s%lld.%0*lld", sign(rng) ? "-" : "", static_cast<long long>(integer(rng)), d,
                    static_cast<long long>(fraction(rng)));
    }
    const std::string text = buf;
    const std::optional<double> v = wns::gnss::parse_real("  " + text);
    ASSERT_TRUE(v.has_value()) << text;
    // Bit for bit: the fixed-point path is exact, as from_chars is.
    EXPECT_EQ(*v, from_chars_value(text)) << text;
    EXPECT_EQ(std::signbit(*v), std::signbit(from_chars_value(text))) << text;
  }
}

TEST(Fields, FieldsOutsideTheFixedPointPathStillParseOrAreRejected) {
  EXPECT_DOUBLE_EQ(*wns::gnss::parse_real(" 0.123456789012D+05"), 12345.6789012);
  EXPECT_DOUBLE_EQ(*wns::gnss::parse_real("-1.5e-3"), -1.5e-3);
  EXPECT_DOUBLE_EQ(*wns::gnss::parse_real("12345678901234567.5"), 12345678901234567.5);  // 18 digits
  EXPECT_DOUBLE_EQ(*wns::gnss::parse_real("+20.25"), 20.25);
  EXPECT_DOUBLE_EQ(*wns::gnss::parse_real(".5"), 0.5);
  EXPECT_FALSE(wns::gnss::parse_real("1.2.3").has_value());
  EXPECT_FALSE(wns::gnss::parse_real("-").has_value());
  EXPECT_FALSE(wns::gnss::parse_real(".").has_value());
  EXPECT_FALSE(wns::gnss::parse_real("12 34").has_value());
  EXPECT_FALSE(wns::gnss::parse_real("-+1").has_value());
  EXPECT_FALSE(wns::gnss::parse_real("1x").has_value());
  EXPECT_FALSE(wns::gnss::parse_real("       ").has_value());
  EXPECT_FALSE(wns::gnss::parse_real("nan").has_value());
}

}  // namespace

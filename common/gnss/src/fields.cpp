#include "wns/gnss/fields.hpp"

#include "wns/gnss/diagnostics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace wns::gnss {

namespace {

// Hand loops: find_first_not_of with a set calls memchr once per character,
// which was a quarter of the time of reading an observation file.
bool blank_char(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trimmed(std::string_view f) {
  std::size_t b = 0;
  std::size_t e = f.size();
  while (b < e && blank_char(f[b])) ++b;
  while (e > b && blank_char(f[e - 1])) --e;
  return f.substr(b, e - b);
}

// The text of a number without blanks around it and without one leading '+'
// (which std::from_chars does not take); empty when there is nothing or a
// blank inside, or a sign after the '+'.
std::string_view number_text(std::string_view field) {
  std::string_view s = trimmed(field);
  for (char c : s) {
    if (c == ' ' || c == '\t') return {};
  }
  if (s.empty()) return {};
  if (s.front() == '+') {
    s.remove_prefix(1);
    if (s.empty() || s.front() == '+' || s.front() == '-') return {};
  }
  return s;
}

// The seconds of a date and time: an integer field (I2) or a real one.
std::optional<double> parse_second(std::string_view field, bool whole) {
  if (!whole) return parse_real(field);
  const std::optional<int> s = parse_int(field);
  if (!s) return std::nullopt;
  return static_cast<double>(*s);
}

}  // namespace

std::string to_string(const ParseError& e) { return e.file + ":" + std::to_string(e.line) + ": " + e.message; }

std::string column(const std::string& line, std::size_t start, std::size_t width) {
  if (start >= line.size()) return std::string();
  return line.substr(start, width);
}

std::string_view column_view(std::string_view line, std::size_t start, std::size_t width) {
  if (start >= line.size()) return {};
  return line.substr(start, width);
}

bool is_blank(std::string_view field) {
  for (char c : field) {
    if (!blank_char(c)) return false;
  }
  return true;
}

namespace {

// A fixed-point field, blanks then [-]digits[.digits] then blanks, with at most 15 digits in all, read in
// one pass: the integer N of its digits is exact in a double, and so is 10^k for its k decimals, so
// N / 10^k is the correctly rounded value, the same double std::from_chars gives. Anything else (an
// exponent, a '+', more digits, a blank inside) is left to the general path.
std::optional<double> fixed_point(std::string_view f) {
  static constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  std::size_t i = 0;
  const std::size_t end = f.size();
  while (i < end && blank_char(f[i])) ++i;
  const bool negative = i < end && f[i] == '-';
  if (negative) ++i;
  std::int64_t n = 0;
  int digits = 0;
  int decimals = -1;  // -1: no point yet
  for (; i < end && !blank_char(f[i]); ++i) {
    const char c = f[i];
    if (c == '.' && decimals < 0) {
      decimals = 0;
      continue;
    }
    if (c < '0' || c > '9' || ++digits > 15) return std::nullopt;
    n = 10 * n + (c - '0');
    if (decimals >= 0) ++decimals;
  }
  while (i < end && blank_char(f[i])) ++i;
  if (digits == 0 || i != end) return std::nullopt;
  const double v = static_cast<double>(n) / kPowersOfTen[std::max(decimals, 0)];
  return negative ? -v : v;
}

}  // namespace

std::optional<double> parse_real(std::string_view field) {
  if (const std::optional<double> v = fixed_point(field)) return v;
  const std::string_view s = number_text(field);
  // RINEX fields are at most 19 characters (D19.12); a longer one is not a field.
  constexpr std::size_t kMaxChars = 64;
  if (s.empty() || s.size() > kMaxChars) return std::nullopt;
  char buf[kMaxChars];
  for (std::size_t i = 0; i < s.size(); ++i) buf[i] = (s[i] == 'D' || s[i] == 'd') ? 'E' : s[i];
  double v = 0.0;
  const auto [end, ec] = std::from_chars(buf, buf + s.size(), v);
  // inf and nan parse but are no field value.
  if (ec != std::errc() || end != buf + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> parse_int(std::string_view field) {
  const std::string_view s = number_text(field);
  if (s.empty()) return std::nullopt;
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<CalendarTime> parse_calendar(const std::string& line, const CalendarColumns& c) {
  const auto y = parse_int(column_view(line, c.year, c.year_width));
  const auto mo = parse_int(column_view(line, c.month, 2));
  const auto d = parse_int(column_view(line, c.day, 2));
  const auto h = parse_int(column_view(line, c.hour, 2));
  const auto mi = parse_int(column_view(line, c.minute, 2));
  const auto s = parse_second(column_view(line, c.second, c.second_width), c.whole_second);
  if (!y || !mo || !d || !h || !mi || !s) return std::nullopt;
  return CalendarTime{c.two_digit_year ? full_year(*y) : *y, *mo, *d, *h, *mi, *s};
}

std::string trim_right(const std::string& s) {
  const std::size_t e = s.find_last_not_of(" \r\n\t");
  return e == std::string::npos ? std::string() : s.substr(0, e + 1);
}

bool LineReader::next(std::string& line) {
  if (has_pushed_) {
    line = pushed_;
    has_pushed_ = false;
    ++line_no_;
    return true;
  }
  if (!std::getline(in_, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ++line_no_;
  return true;
}

void LineReader::push_back(const std::string& line) {
  pushed_ = line;
  has_pushed_ = true;
  --line_no_;
}

}  // namespace wns::gnss

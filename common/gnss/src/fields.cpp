#include "wns/gnss/fields.hpp"

#include "wns/gnss/diagnostics.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace wns::gnss {

namespace {
std::string trimmed(const std::string& f) {
  const std::size_t b = f.find_first_not_of(" \t\r");
  if (b == std::string::npos) return std::string();
  const std::size_t e = f.find_last_not_of(" \t\r");
  return f.substr(b, e - b + 1);
}
}  // namespace

std::string to_string(const ParseError& e) { return e.file + ":" + std::to_string(e.line) + ": " + e.message; }

std::string column(const std::string& line, std::size_t start, std::size_t width) {
  if (start >= line.size()) return std::string();
  return line.substr(start, width);
}

bool is_blank(const std::string& field) { return field.find_first_not_of(" \t\r") == std::string::npos; }

std::optional<double> parse_real(const std::string& field) {
  std::string s = trimmed(field);
  if (s.empty() || s.find_first_of(" \t") != std::string::npos) return std::nullopt;
  for (char& ch : s) {
    if (ch == 'D' || ch == 'd') ch = 'E';
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> parse_int(const std::string& field) {
  const std::string s = trimmed(field);
  if (s.empty() || s.find_first_of(" \t") != std::string::npos) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE || v > 2147483647L || v < -2147483647L) return std::nullopt;
  return static_cast<int>(v);
}

std::string trim_right(const std::string& s) {
  const std::size_t e = s.find_last_not_of(" \r\n\t");
  return e == std::string::npos ? std::string() : s.substr(0, e + 1);
}

}  // namespace wns::gnss

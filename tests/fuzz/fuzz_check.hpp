// Invariant checks shared by the fuzz targets: a violated invariant prints
// what failed and traps, which libFuzzer reports as a crash and saves the input.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#define WNS_FUZZ_CHECK(cond)                                                                 \
  do {                                                                                       \
    if (!(cond)) {                                                                           \
      std::fprintf(stderr, "%s:%d: fuzz invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      __builtin_trap();                                                                      \
    }                                                                                        \
  } while (false)

namespace wns::fuzz {

/// Lines of a text as a line-oriented reader counts them (a last line without '\n' counts).
inline long line_count(const std::uint8_t* data, std::size_t size) {
  long lines = 0;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') ++lines;
  }
  if (size > 0 && data[size - 1] != '\n') ++lines;
  return lines;
}

/// The input as a string (the text decoders read std::istream).
inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A GPS time a decoder may return: finite, time of week in [0, 604800) s.
template <typename Time>
bool is_normal_gps_time(const Time& t) {
  return std::isfinite(t.tow_s) && t.tow_s >= 0.0 && t.tow_s < 604800.0;
}

}  // namespace wns::fuzz

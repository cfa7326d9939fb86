// Time constants, the one place they are defined. Leap seconds are not
// constants: their only source is the table of common/gnss gnss_time.cpp.
#pragma once

#include <cstdint>

namespace wns::nav {

constexpr std::int64_t kSecondsPerWeek = 604800;
constexpr double kSecondsPerWeek_s = 604800.0;
constexpr std::int64_t kNanosecondsPerWeek = kSecondsPerWeek * 1000000000LL;

}  // namespace wns::nav

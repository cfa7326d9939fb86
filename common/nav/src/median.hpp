// The median the robust rules of the GNSS filters take (clock steps, drift steps and clock resets).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace wns::nav {

/// The upper median of a non-empty v (the middle element of an odd count).
inline double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace wns::nav

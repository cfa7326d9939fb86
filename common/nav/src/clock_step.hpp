// The receiver clock step both filters take in before their gates
// (gnss_only_filter.cpp, filter_clock_jump.cpp (C1)).
#pragma once

#include "median.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace wns::nav {

/// The offset most of an epoch's pseudoranges share: when more than half of at least two lie outside
/// their gates (v_i^2 > gate s_i, v_i = measured - predicted, s_i its prior variance), the median of
/// the v_i; none otherwise.
inline std::optional<double> common_clock_step(std::vector<double> v, const std::vector<double>& s, double gate) {
  int outside = 0;
  for (std::size_t i = 0; i < v.size(); ++i) outside += v[i] * v[i] > gate * s[i] ? 1 : 0;
  const auto n = static_cast<std::ptrdiff_t>(v.size());
  if (n < 2 || outside * 2 <= n) return std::nullopt;
  return median(std::move(v));
}

}  // namespace wns::nav

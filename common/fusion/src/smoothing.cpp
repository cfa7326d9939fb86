#include "wns/fusion/smoothing.hpp"

#include <algorithm>

namespace wns::fusion {

SmoothedWalk smooth_walk(const nav::WnsGpsFilter& filter, nav::SmootherStore& store) {
  return nav::smooth_walk(store, filter.node());
}

std::optional<std::size_t> node_at(const SmoothedWalk& walk, double t_s) {
  const auto it = std::lower_bound(walk.nominal.begin(), walk.nominal.end(), t_s,
                                   [](const nav::WnsNominal& x, double t) { return x.t_s < t; });
  if (it == walk.nominal.end() || it->t_s != t_s) return std::nullopt;
  return static_cast<std::size_t>(it - walk.nominal.begin());
}

nav::NavSolution smoothed_solution(const SmoothedWalk& walk, std::size_t node, const nav::LocalFrame& frame,
                                   double protection_level_risk) {
  return nav::solution_of(walk.nominal[node], walk.covariance[node], frame, protection_level_risk);
}

std::vector<Pose> smoothed_poses(const std::vector<Pose>& poses, const SmoothedWalk& walk, const nav::LocalFrame& frame,
                                 double protection_level_risk, int& left_out) {
  std::vector<Pose> out;
  left_out = 0;
  for (const Pose& p : poses) {
    const std::optional<std::size_t> node = node_at(walk, p.solution.t_s);
    if (!node) {
      ++left_out;
      continue;
    }
    out.push_back(p);
    out.back().solution = smoothed_solution(walk, *node, frame, protection_level_risk);
  }
  return out;
}

}  // namespace wns::fusion

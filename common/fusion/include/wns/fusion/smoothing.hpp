// A wearer's walk smoothed after the fact: the fixed-interval RTS smoother
// (wns/nav/smoother.hpp) over the records its filter left, and its poses
// with their solutions replaced by the smoothed states.
#pragma once

#include "wns/fusion/engine.hpp"

#include <wns/nav/smoother.hpp>

#include <optional>
#include <string>
#include <vector>

namespace wns::fusion {

using nav::SmoothedWalk;

/// Smooths what `store` holds of `filter` (the wearer's, which recorded into it since it started).
SmoothedWalk smooth_walk(const nav::WnsGpsFilter& filter, nav::SmootherStore& store);

/// The smoothed node of the step at t_s (the node whose nominal time it is), or none.
std::optional<std::size_t> node_at(const SmoothedWalk& walk, double t_s);

/// The solution of a smoothed node, as WnsGpsFilter::solution() gives a filtered one.
nav::NavSolution smoothed_solution(const SmoothedWalk& walk, std::size_t node, const nav::LocalFrame& frame,
                                   double protection_level_risk);

/// The poses with the smoothed solution at their step's time; a pose with no node there
/// (before the filter started) is left out and counted in `left_out`.
std::vector<Pose> smoothed_poses(const std::vector<Pose>& poses, const SmoothedWalk& walk, const nav::LocalFrame& frame,
                                 double protection_level_risk, int& left_out);

}  // namespace wns::fusion

// A pose as the JSON line wns-echo --format json prints (same keys, units
// and precision), for tools that write poses without DDS (wns-fuse --poses),
// so that the same scripts compare them with a live run's.
#pragma once

#include "wns/fusion/engine.hpp"

#include <string>

namespace wns::fusion {

/// One line, ending in '\n'.
std::string pose_json_line(const Pose& pose, int gps_week);

}  // namespace wns::fusion

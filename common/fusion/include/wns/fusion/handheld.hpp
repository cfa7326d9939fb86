// The filter tuning for a handheld receiver and IMU on a real walk (the
// Longmont walk, tests/data/walk-longmont-2025): the multipath variant
// (exact step, epochs interpolated inside the step that holds them, a
// Gauss-Markov multipath state per satellite) with start uncertainties for
// a start estimated from the data (walk_start.hpp) and the noise of a body
// swaying the device. wns-fuse runs with it; wns-fusion with
// filter.tuning=handheld.
#pragma once

#include "wns/nav/filter.hpp"

namespace wns::fusion {

nav::FilterOptions handheld_filter_options();

}  // namespace wns::fusion

// Plots what the paper's Fig. 6-8 show, with gnuplot.
#pragma once

#include "wns/sim/runner.hpp"

#include <string>

namespace wns::sim_cli {

/// Writes a PNG of horizontal error, heading error and gyro bias estimate
/// against step. Returns an empty string on success, else the reason.
std::string plot_report(const sim::MonteCarloResult& result, const std::string& png_path);

}  // namespace wns::sim_cli

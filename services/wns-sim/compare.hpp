// wns-sim --compare: scores poses a live run published (JSON lines from
// wns-echo --format json) against the simulated truth of the same walks,
// beside the same filter run offline and WNS alone, and plots the track.
#pragma once

#include "wns/sim/scenario.hpp"

#include <cstdint>
#include <string>

namespace wns::sim_cli {

struct CompareRequest {
  std::string poses_path;
  std::string filter = "tightly_coupled_multipath";
  std::string device_prefix = "wearer";
  int first_run = 0;
  std::uint64_t seed = 0;
  std::string plot_path;  ///< empty: no plot
};

/// Prints one line per wearer and a total; returns the process exit status.
int compare_live_run(const sim::Scenario& s, const CompareRequest& request);

}  // namespace wns::sim_cli

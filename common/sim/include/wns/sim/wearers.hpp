// Simulated wearers for the gateways: wearer k walks run (first_run + k) of
// a scenario, so the sensor and GNSS gateways, given the same scenario,
// seed and wearer count, produce the two halves of the same walks.
#pragma once

#include "wns/sim/generator.hpp"
#include "wns/sim/scenario.hpp"

#include <string>
#include <vector>

namespace wns::sim {

struct SimulatedWearer {
  std::string device_id;
  int run = 0;
  RunData data;
};

/// Device ids are prefix + "-" + the wearer number in three or more digits (wearer-000, ...).
std::vector<SimulatedWearer> simulated_wearers(const Scenario& s, int count, int first_run, std::uint64_t seed,
                                               const std::string& prefix);
std::string wearer_id(const std::string& prefix, int k);

}  // namespace wns::sim

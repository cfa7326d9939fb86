#include "wns/sim/wearers.hpp"

#include <cstdio>

namespace wns::sim {

std::string wearer_id(const std::string& prefix, int k) {
  char number[16];
  std::snprintf(number, sizeof number, "%03d", k);
  return prefix + "-" + number;
}

std::vector<SimulatedWearer> simulated_wearers(const Scenario& s, int count, int first_run, std::uint64_t seed,
                                               const std::string& prefix) {
  const nav::LocalFrame frame(nav::Geodetic{s.lat_deg * nav::kDegToRad, s.lon_deg * nav::kDegToRad, s.height_m});
  std::vector<SimulatedWearer> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    out.push_back({wearer_id(prefix, k), first_run + k, generate_run(s, frame, first_run + k, seed)});
  }
  return out;
}

}  // namespace wns::sim

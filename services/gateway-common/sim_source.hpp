// The simulated input both gateways share: wearers walking a scenario, their
// events in data-time order, paced to the wall clock.
#pragma once

#include "wns/service/config.hpp"
#include "wns/service/pacer.hpp"
#include "wns/sim/wearers.hpp"

#include <functional>
#include <string>
#include <vector>

namespace wns::gateway {

void add_sim_keys(service::Config& config);

struct SimSetup {
  sim::Scenario scenario;
  std::vector<sim::SimulatedWearer> wearers;
  double start_unix_s = 0.0;  ///< wall time of the scenario's start
  double rate = 1.0;
  bool skip_past = true;
};
/// Throws service::ConfigError naming the key.
SimSetup load_sim(const service::Config& config);

/// One event of one wearer in data time.
struct Scheduled {
  double t_s = 0.0;
  std::size_t wearer = 0;
  std::size_t index = 0;  ///< into the wearer's steps or epochs
};
/// The wearers' steps (or epochs) merged in time order.
std::vector<Scheduled> schedule_steps(const std::vector<sim::SimulatedWearer>& wearers);
std::vector<Scheduled> schedule_epochs(const std::vector<sim::SimulatedWearer>& wearers);

struct PublishCounts {
  std::uint64_t sent = 0;
  std::uint64_t skipped = 0;  ///< already past at a late start (skip_past)
};
/// Sends each item at its wall time through write (false: not sent).
PublishCounts publish_paced(const std::vector<Scheduled>& schedule, const SimSetup& setup, service::Pacer& pacer,
                            const std::function<bool(const Scheduled&)>& write);

}  // namespace wns::gateway

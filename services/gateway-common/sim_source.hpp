// The simulated input both gateways share: wearers walking a scenario, their
// events in data-time order, paced to the wall clock.
#pragma once

#include "wns/service/config.hpp"
#include "wns/service/pacer.hpp"

#include "wns/dds/shards.hpp"
#include "wns/sim/wearers.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace wns::gateway {

void add_sim_keys(service::Config& config);
/// The flags of the simulated input that both gateways take (--scenario,
/// --wearers, --rate, --start-at), with the tool's own flags added.
std::map<std::string, std::string> with_sim_flags(std::map<std::string, std::string> flag_keys);

struct SimSetup {
  sim::Scenario scenario;
  std::vector<sim::SimulatedWearer> wearers;
  double start_unix_s = 0.0;  ///< wall time of the scenario's start
  double rate = 1.0;
  bool skip_past = true;
};
/// Throws service::ConfigError naming the key.
SimSetup load_sim(const service::Config& config);
/// The start time, rate and skip_past keys (load_sim reads them too).
void load_timing(const service::Config& config, SimSetup& setup);

/// run.linger_s and run.ack_timeout_s: how a gateway leaves (`what`: "step" or "epoch").
void add_leave_keys(service::Config& config, const std::string& what);
/// Before a gateway leaves: waits at most run.ack_timeout_s for every matched
/// reliable reader to acknowledge what `writers` sent, so that a sample lost on
/// the wire just before the end is asked for again and resent rather than
/// lost with the process. Logs a warning naming the writers that were not
/// acknowledged in time; returns whether all were.
bool flush_before_leaving(const service::Config& config, const std::vector<const dds::WearerWriters*>& writers);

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

/// A gateway's whole run: stop on SIGINT/SIGTERM, the writers of topic with
/// the event QoS (one per shard of the wearers, made before the first sample), the schedule sent at its wall times
/// through write, a linger of run.linger_s, counts logged with `what`. Returns the exit status.
int run_gateway(const service::Config& config, const SimSetup& setup, const std::string& topic,
                const std::string& type_name, const std::vector<Scheduled>& schedule, const std::string& what,
                const std::function<bool(dds::WearerWriters&, const Scheduled&)>& write);

}  // namespace wns::gateway

#include "sim_source.hpp"

#include "wns/dds/participant.hpp"
#include "wns/service/log.hpp"
#include "wns/service/notify.hpp"
#include "wns/service/shutdown.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

namespace wns::gateway {

using service::ConfigError;

void add_sim_keys(service::Config& c) {
  c.add_string("sim.scenario", "", "wns-scenario/1 file the simulated wearers walk");
  c.add_int("sim.wearers", 1, 1, 100000, "", "simulated wearers; wearer k walks run first_run + k");
  c.add_int("sim.first_run", 0, 0, 100000000, "", "Monte Carlo run of the first wearer");
  c.add_int("sim.seed", -1, -1, 4294967295LL, "", "base seed (-1: the scenario's monte_carlo.seed)");
  c.add_string("sim.device_prefix", "wearer", "device ids are PREFIX-000, PREFIX-001, ...");
  c.add_double("sim.start_unix_s", 0.0, 0.0, 1e11, "s",
               "wall-clock Unix time of the scenario's start (0: 2 s after start-up); give paired gateways the same");
  c.add_double("sim.rate", 1.0, 0.0, 10000.0, "", "replay speed (1 real time; 0 as fast as possible)");
  c.add_bool("sim.skip_past", true,
             "on a late start, skip what is already past instead of sending it at once (once sending, what "
             "falls due while the gateway is held up is sent, never skipped)");
}

void add_leave_keys(service::Config& c, const std::string& what) {
  c.add_double("run.linger_s", 1.0, 0.0, 3600.0, "s", "after the last " + what + ", wait this long before leaving");
  c.add_double("run.ack_timeout_s", 2.0, 0.0, 3600.0, "s",
               "before leaving, wait at most this long for the reliable readers to acknowledge every " + what);
}

bool flush_before_leaving(const service::Config& c, const std::vector<const dds::WearerWriters*>& writers) {
  const auto start = std::chrono::steady_clock::now();
  const double timeout_s = c.get_double("run.ack_timeout_s");
  std::string unacknowledged;
  bool all = true;
  for (const dds::WearerWriters* w : writers) {
    const double spent_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    all = w->wait_for_acknowledgments(std::max(0.0, timeout_s - spent_s), &unacknowledged) && all;
  }
  if (!all) {
    service::log_warn("leaving with samples that reliable readers did not acknowledge within run.ack_timeout_s: " +
                      unacknowledged);
  }
  return all;
}

std::map<std::string, std::string> with_sim_flags(std::map<std::string, std::string> flag_keys) {
  flag_keys.insert({{"--scenario", "sim.scenario"},
                    {"--wearers", "sim.wearers"},
                    {"--rate", "sim.rate"},
                    {"--start-at", "sim.start_unix_s"}});
  return flag_keys;
}

SimSetup load_sim(const service::Config& c) {
  SimSetup out;
  if (c.get_string("sim.scenario").empty()) throw ConfigError("sim.scenario: a scenario file is needed for input sim");
  try {
    out.scenario = sim::load_scenario(c.get_string("sim.scenario"));
  } catch (const sim::ScenarioError& e) {
    throw ConfigError(std::string("sim.scenario: ") + e.what());
  }
  const long long seed = c.get_int("sim.seed");
  out.wearers = sim::simulated_wearers(
      out.scenario, static_cast<int>(c.get_int("sim.wearers")), static_cast<int>(c.get_int("sim.first_run")),
      seed < 0 ? out.scenario.seed : static_cast<std::uint64_t>(seed), c.get_string("sim.device_prefix"));
  load_timing(c, out);
  return out;
}

void load_timing(const service::Config& c, SimSetup& out) {
  out.start_unix_s = c.get_double("sim.start_unix_s");
  if (out.start_unix_s == 0.0) out.start_unix_s = std::floor(service::Pacer::now_unix_s()) + 2.0;
  out.rate = c.get_double("sim.rate");
  out.skip_past = c.get_bool("sim.skip_past");
}

namespace {
template <class Get>
std::vector<Scheduled> merge(const std::vector<sim::SimulatedWearer>& wearers, Get get) {
  std::vector<Scheduled> out;
  for (std::size_t w = 0; w < wearers.size(); ++w) {
    const auto& items = get(wearers[w]);
    for (std::size_t i = 0; i < items.size(); ++i) out.push_back({items[i].t_s, w, i});
  }
  std::stable_sort(out.begin(), out.end(), [](const Scheduled& a, const Scheduled& b) { return a.t_s < b.t_s; });
  return out;
}
}  // namespace

std::vector<Scheduled> schedule_steps(const std::vector<sim::SimulatedWearer>& wearers) {
  return merge(
      wearers, [](const sim::SimulatedWearer& w) -> const auto& { return w.data.steps; });
}

std::vector<Scheduled> schedule_epochs(const std::vector<sim::SimulatedWearer>& wearers) {
  return merge(
      wearers, [](const sim::SimulatedWearer& w) -> const auto& { return w.data.epochs; });
}

PublishCounts publish_paced(const std::vector<Scheduled>& schedule, const SimSetup& setup, service::Pacer& pacer,
                            const std::function<bool(const Scheduled&)>& write) {
  PublishCounts counts;
  // A late start skips what is already past; once sending, a gateway held up (a loaded machine, a
  // stopped process) sends what fell due meanwhile at once: nothing is dropped mid-walk.
  bool sending = false;
  for (const Scheduled& item : schedule) {
    const double wall = setup.start_unix_s + (item.t_s - setup.scenario.gps_tow_s) / std::max(setup.rate, 1e-9);
    if (!sending && setup.skip_past && setup.rate > 0.0 && wall < service::Pacer::now_unix_s() - 0.5) {
      ++counts.skipped;
      continue;
    }
    sending = true;
    if (!pacer.wait_until(item.t_s)) break;
    if (write(item)) ++counts.sent;
  }
  return counts;
}

int run_gateway(const service::Config& config, const SimSetup& setup, const std::string& topic,
                const std::string& type_name, const std::vector<Scheduled>& schedule, const std::string& what,
                const std::function<bool(dds::WearerWriters&, const Scheduled&)>& write) {
  service::Pacer pacer(setup.start_unix_s, setup.scenario.gps_tow_s, setup.rate);
  // The watchdog is pinged from the publishing thread only: between items
  // and while it waits for the next one, so a writer that blocks stops the pings.
  const service::Notifier& notifier = service::systemd_notifier();
  service::WatchdogPing watchdog(notifier);
  pacer.set_tick([&watchdog] { watchdog.kick(); }, watchdog.period());
  service::ShutdownSignals signals([&pacer](int sig) {
    service::log_info("signal " + std::to_string(sig) + ": stopping");
    pacer.stop();
  });
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::WearerWriters> writers;
  try {
    const dds::DdsOptions options = dds::dds_options(config);
    participant = std::make_unique<dds::Participant>(options);
    std::vector<std::string> ids;
    for (const sim::SimulatedWearer& w : setup.wearers) ids.push_back(w.device_id);
    writers = std::make_unique<dds::WearerWriters>(*participant, topic, type_name, "event_writer", options.shards, ids);
  } catch (const dds::DdsError& e) {
    service::log_error(e.what());
    return service::kExitDds;
  }
  const std::string summary = "wearers: " + std::to_string(setup.wearers.size()) + ", " + what + " " +
                              std::to_string(schedule.size());
  service::log_info(summary);
  // Ready: the input (scenario or file) is loaded and the writer exists.
  notifier.ready("publishing " + summary);
  watchdog.kick();
  const PublishCounts counts = publish_paced(schedule, setup, pacer, [&](const Scheduled& item) {
    watchdog.kick();
    return write(*writers, item);
  });
  if (!pacer.stopped()) {
    notifier.status(what + " sent " + std::to_string(counts.sent) + ", lingering");
    pacer.sleep_for(config.get_double("run.linger_s"));
  }
  notifier.stopping();
  flush_before_leaving(config, {writers.get()});
  service::log_info(what + " sent " + std::to_string(counts.sent) + ", skipped as past " +
                    std::to_string(counts.skipped));
  return service::kExitOk;
}

}  // namespace wns::gateway

// wns-gnss-gateway: publishes each receiver's GNSS epochs (pseudoranges with
// the satellite states at transmission) on wns_gnss_epoch, keyed by the
// wearer's device id. Input: a simulated receiver per simulated wearer (the
// same walks as wns-sensor-gateway's, given the same scenario, seed and count).
#include "rinex_input.hpp"
#include "sim_source.hpp"

#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/pacer.hpp"
#include "wns/service/shutdown.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <thread>

using namespace wns;

int main(int argc, char** argv) {
  service::Config config;
  service::add_common_keys(config);
  gateway::add_sim_keys(config);
  config.add_string("input.kind", "sim", "sim (a simulated receiver per simulated wearer) or rinex (files)",
                    [](const std::string& v) { return v == "sim" || v == "rinex" ? "" : "must be sim or rinex"; });
  gnss_gateway::add_rinex_keys(config);
  config.add_double("run.linger_s", 1.0, 0.0, 3600.0, "s", "after the last epoch, wait this long before leaving");
  const service::CliSpec spec{"wns-gnss-gateway",
                              "Publishes GNSS epochs (raw pseudoranges, Doppler, C/N0 and satellite states) per wearer.",
                              {{"--input", "input.kind"},
                               {"--obs", "rinex.obs"},
                               {"--nav", "rinex.nav"},
                               {"--device-id", "rinex.device_id"},
                               {"--scenario", "sim.scenario"},
                               {"--wearers", "sim.wearers"},
                               {"--rate", "sim.rate"},
                               {"--start-at", "sim.start_unix_s"}}};
  const int parsed = service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  gateway::SimSetup setup;
  if (config.get_string("input.kind") == "rinex") {
    // A RINEX file is one receiver: it becomes a wearer of its own with no steps.
    gnss_gateway::RinexEpochs rinex;
    try {
      rinex = gnss_gateway::load_rinex(config);
    } catch (const service::ConfigError& e) {
      std::cerr << "wns-gnss-gateway: " << e.what() << "\n";
      return service::kExitConfig;
    }
    service::log_info("RINEX epochs " + std::to_string(rinex.epochs.size()) + ", unusable " +
                      std::to_string(rinex.unusable_epochs) + ", file errors " + std::to_string(rinex.file_errors));
    setup.scenario.gps_week = rinex.gps_week;
    setup.scenario.gps_tow_s = rinex.epochs.front().t_s;
    sim::SimulatedWearer receiver;
    receiver.device_id = config.get_string("rinex.device_id");
    receiver.data.epochs = std::move(rinex.epochs);
    setup.wearers.push_back(std::move(receiver));
    gateway::load_timing(config, setup);
  } else {
    try {
      setup = gateway::load_sim(config);
    } catch (const service::ConfigError& e) {
      std::cerr << "wns-gnss-gateway: " << e.what() << "\n";
      return service::kExitConfig;
    }
  }
  std::vector<std::uint64_t> numbers(setup.wearers.size(), 0);
  return gateway::run_gateway(config, setup, wns::dds::topic::kGnss, wns::dds::gnss_type(),
                              gateway::schedule_epochs(setup.wearers), "epochs",
                              [&](eprosima::fastdds::dds::DataWriter* writer, const gateway::Scheduled& item) {
                                const sim::SimulatedWearer& w = setup.wearers[item.wearer];
                                msg::GnssEpoch m = wns::dds::to_msg(w.device_id, setup.scenario.gps_week,
                                                                    numbers[item.wearer]++, w.data.epochs[item.index]);
                                return static_cast<bool>(writer->write(&m));
                              });
}

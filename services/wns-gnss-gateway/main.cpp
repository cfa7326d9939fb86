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
    setup.rate = config.get_double("sim.rate");
    setup.start_unix_s = config.get_double("sim.start_unix_s");
    if (setup.start_unix_s == 0.0) setup.start_unix_s = std::floor(service::Pacer::now_unix_s()) + 2.0;
    setup.skip_past = config.get_bool("sim.skip_past");
  } else {
    try {
      setup = gateway::load_sim(config);
    } catch (const service::ConfigError& e) {
      std::cerr << "wns-gnss-gateway: " << e.what() << "\n";
      return service::kExitConfig;
    }
  }
  service::Pacer pacer(setup.start_unix_s, setup.scenario.gps_tow_s, setup.rate);
  service::ShutdownSignals signals([&pacer](int sig) {
    service::log_info("signal " + std::to_string(sig) + ": stopping");
    pacer.stop();
  });
  std::unique_ptr<wns::dds::Participant> participant;
  eprosima::fastdds::dds::DataWriter* writer = nullptr;
  try {
    participant = std::make_unique<wns::dds::Participant>(wns::dds::dds_options(config));
    writer = participant->writer(wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_writer");
  } catch (const wns::dds::DdsError& e) {
    service::log_error(e.what());
    return service::kExitDds;
  }
  const std::vector<gateway::Scheduled> schedule = gateway::schedule_epochs(setup.wearers);
  service::log_info("receivers: " + std::to_string(setup.wearers.size()) + ", epochs " +
                    std::to_string(schedule.size()));
  std::vector<std::uint64_t> numbers(setup.wearers.size(), 0);
  const gateway::PublishCounts counts = gateway::publish_paced(schedule, setup, pacer, [&](const gateway::Scheduled& item) {
    const sim::SimulatedWearer& w = setup.wearers[item.wearer];
    msg::GnssEpoch m = wns::dds::to_msg(w.device_id, setup.scenario.gps_week, numbers[item.wearer]++,
                                   w.data.epochs[item.index]);
    return static_cast<bool>(writer->write(&m));
  });
  if (!pacer.stopped()) std::this_thread::sleep_for(std::chrono::duration<double>(config.get_double("run.linger_s")));
  service::log_info("epochs sent " + std::to_string(counts.sent) + ", skipped as past " + std::to_string(counts.skipped));
  return service::kExitOk;
}

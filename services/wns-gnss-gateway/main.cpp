// wns-gnss-gateway: publishes each receiver's GNSS epochs (pseudoranges with
// the satellite states at transmission) on wns_gnss_epoch, keyed by the
// wearer's device id. Input: a simulated receiver per simulated wearer (the
// same walks as wns-sensor-gateway's, given the same scenario, seed and count).
#include "sim_source.hpp"

#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/pacer.hpp"
#include "wns/service/shutdown.hpp"

#include <iostream>
#include <memory>
#include <thread>

using namespace wns;

int main(int argc, char** argv) {
  service::Config config;
  service::add_common_keys(config);
  gateway::add_sim_keys(config);
  config.add_string("input.kind", "sim", "sim (a simulated receiver per simulated wearer)",
                    [](const std::string& v) { return v == "sim" ? "" : "must be sim"; });
  config.add_double("run.linger_s", 1.0, 0.0, 3600.0, "s", "after the last epoch, wait this long before leaving");
  const service::CliSpec spec{"wns-gnss-gateway",
                              "Publishes GNSS epochs (raw pseudoranges, Doppler, C/N0 and satellite states) per wearer.",
                              {{"--scenario", "sim.scenario"},
                               {"--wearers", "sim.wearers"},
                               {"--rate", "sim.rate"},
                               {"--start-at", "sim.start_unix_s"}}};
  const int parsed = service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  gateway::SimSetup setup;
  try {
    setup = gateway::load_sim(config);
  } catch (const service::ConfigError& e) {
    std::cerr << "wns-gnss-gateway: " << e.what() << "\n";
    return service::kExitConfig;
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
  service::log_info("simulated receivers: " + std::to_string(setup.wearers.size()) + ", epochs " +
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

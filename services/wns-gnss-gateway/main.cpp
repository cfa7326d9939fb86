// wns-gnss-gateway: publishes each receiver's GNSS epochs (pseudoranges with
// the satellite states at transmission) on wns_gnss_epoch, keyed by the
// wearer's device id. Input: a simulated receiver per simulated wearer (the
// same walks as wns-sensor-gateway's, given the same scenario, seed and count),
// RINEX files or a UBX log replayed at recorded pace, or a u-blox receiver
// live over TCP or a serial port.
#include "rinex_input.hpp"
#include "sim_source.hpp"
#include "ubx_input.hpp"

#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/pacer.hpp"
#include "wns/service/shutdown.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

using namespace wns;

namespace {

// A live receiver: each epoch is published as soon as the stream completes it.
int run_live(const service::Config& config) {
  // Signals first: the threads DDS starts then inherit the blocked set.
  std::mutex stop_mutex;
  std::function<void()> stop;
  bool stopping = false;
  service::ShutdownSignals signals([&](int sig) {
    service::log_info("signal " + std::to_string(sig) + ": stopping");
    std::lock_guard<std::mutex> lock(stop_mutex);
    stopping = true;
    if (stop) stop();
  });
  const std::string device = config.get_string("ubx.device_id");
  std::unique_ptr<wns::dds::Participant> participant;
  eprosima::fastdds::dds::DataWriter* writer = nullptr;
  std::unique_ptr<wns::dds::WearerWriters> writers;
  try {
    const wns::dds::DdsOptions dds_options = wns::dds::dds_options(config);
    participant = std::make_unique<wns::dds::Participant>(dds_options);
    writers = std::make_unique<wns::dds::WearerWriters>(*participant, wns::dds::topic::kGnss, wns::dds::gnss_type(),
                                                        "event_writer", dds_options.shards,
                                                        std::vector<std::string>{device});
    writer = writers->for_device(device);
  } catch (const wns::dds::DdsError& e) {
    service::log_error(e.what());
    return service::kExitDds;
  }
  std::uint64_t number = 0;
  std::uint64_t sent = 0;
  int status = service::kExitOk;
  try {
    status = gnss_gateway::run_ubx_stream(
        config,
        [&](const gnss_gateway::UbxEpochs::Epoch& e) {
          msg::GnssEpoch m = wns::dds::to_msg(device, e.gps_week, number++, e.epoch);
          if (writer->write(&m)) ++sent;
        },
        [&](std::function<void()> f) {
          std::lock_guard<std::mutex> lock(stop_mutex);
          stop = std::move(f);
          if (stopping) stop();
        });
  } catch (const service::ConfigError& e) {
    std::cerr << "wns-gnss-gateway: " << e.what() << "\n";
    return service::kExitConfig;
  }
  gateway::flush_before_leaving(config, {writers.get()});
  service::log_info("epochs sent " + std::to_string(sent) + " of " + std::to_string(number));
  return status;
}

// The keys of every input kind, beside the common ones.
void declare_keys(service::Config& config) {
  service::add_common_keys(config);
  gateway::add_sim_keys(config);
  config.add_string(
      "input.kind", "sim",
      "sim (a simulated receiver per simulated wearer), rinex or ubx (files), ubx-tcp or ubx-serial (live receiver)",
      [](const std::string& v) {
        return v == "sim" || v == "rinex" || v == "ubx" || v == "ubx-tcp" || v == "ubx-serial"
                   ? ""
                   : "must be sim, rinex, ubx, ubx-tcp or ubx-serial";
      });
  gnss_gateway::add_rinex_keys(config);
  gnss_gateway::add_ubx_keys(config);
  gateway::add_leave_keys(config, "epoch");
}

}  // namespace

int main(int argc, char** argv) {
  service::Config config;
  declare_keys(config);
  const service::CliSpec spec{
      "wns-gnss-gateway", "Publishes GNSS epochs (raw pseudoranges, Doppler, C/N0 and satellite states) per wearer.",
      gateway::with_sim_flags({{"--input", "input.kind"},
                               {"--obs", "rinex.obs"},
                               {"--nav", "rinex.nav"},
                               {"--device-id", "rinex.device_id"},
                               {"--ubx", "ubx.file"},
                               {"--ubx-tcp", "ubx.tcp"},
                               {"--ubx-serial", "ubx.serial"}})};
  const int parsed = service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  const std::string kind = config.get_string("input.kind");
  if (kind == "ubx-tcp" || kind == "ubx-serial") return run_live(config);
  gateway::SimSetup setup;
  if (kind == "ubx") {
    std::vector<gnss_gateway::UbxEpochs::Epoch> epochs;
    try {
      epochs = gnss_gateway::load_ubx_file(config);
    } catch (const service::ConfigError& e) {
      std::cerr << "wns-gnss-gateway: " << e.what() << "\n";
      return service::kExitConfig;
    }
    setup.scenario.gps_week = epochs.front().gps_week;
    setup.scenario.gps_tow_s = epochs.front().epoch.t_s;
    sim::SimulatedWearer receiver;
    receiver.device_id = config.get_string("ubx.device_id");
    for (auto& e : epochs) receiver.data.epochs.push_back(std::move(e.epoch));
    setup.wearers.push_back(std::move(receiver));
    gateway::load_timing(config, setup);
  } else if (kind == "rinex") {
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
                              [&](wns::dds::WearerWriters& writers, const gateway::Scheduled& item) {
                                const sim::SimulatedWearer& w = setup.wearers[item.wearer];
                                msg::GnssEpoch m = wns::dds::to_msg(w.device_id, setup.scenario.gps_week,
                                                                    numbers[item.wearer]++, w.data.epochs[item.index]);
                                return static_cast<bool>(writers.for_device(w.device_id)->write(&m));
                              });
}

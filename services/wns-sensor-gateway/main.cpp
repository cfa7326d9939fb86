// wns-sensor-gateway: runs the WNS front end on a wearer's IMU and publishes
// its IMU batches (wns_imu_batch) and detected steps (wns_step_event), keyed
// by the device id. Inputs: simulated wearers driven by a wns-scenario/1
// file (their step events), or wearable devices over serial, UDP or TCP
// (delimited Protobuf ImuBatch frames, idl/wearable_imu.proto) or a CSV file,
// through one WNS front end per device.
#include "device_input.hpp"
#include "sim_source.hpp"

#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/pacer.hpp"
#include "wns/service/shutdown.hpp"

#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

using namespace wns;

int main(int argc, char** argv) {
  service::Config config;
  service::add_common_keys(config);
  gateway::add_sim_keys(config);
  config.add_string("input.kind", "sim", "sim (simulated wearers' step events), udp, tcp, serial or csv",
                    [](const std::string& v) {
                      return v == "sim" || v == "udp" || v == "tcp" || v == "serial" || v == "csv"
                                 ? ""
                                 : "must be sim, udp, tcp, serial or csv";
                    });
  sensor_gateway::add_device_keys(config);
  gateway::add_leave_keys(config, "step");
  const service::CliSpec spec{
      "wns-sensor-gateway", "Publishes each wearer's IMU batches and detected steps.",
      gateway::with_sim_flags({{"--input", "input.kind"}, {"--udp-port", "udp.port"}, {"--csv", "csv.path"}})};
  const int parsed = service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  if (config.get_string("input.kind") != "sim") {
    try {
      sensor_gateway::check_device_keys(config);
    } catch (const service::ConfigError& e) {
      std::cerr << "wns-sensor-gateway: " << e.what() << "\n";
      return service::kExitConfig;
    }
    std::function<void()> stop_input;
    std::mutex stop_mutex;
    bool stop_requested = false;
    service::ShutdownSignals device_signals([&](int sig) {
      service::log_info("signal " + std::to_string(sig) + ": stopping");
      const std::lock_guard<std::mutex> lock(stop_mutex);
      stop_requested = true;
      if (stop_input) stop_input();
    });
    try {
      const wns::dds::DdsOptions dds_options = wns::dds::dds_options(config);
      wns::dds::Participant participant(dds_options);
      // A CSV file's device is known before its first sample; devices over the network are met as they come.
      const std::vector<std::string> known{config.get_string("csv.device_id")};
      const std::uint32_t shards = dds_options.shards;
      wns::dds::WearerWriters imu(participant, wns::dds::topic::kImu, wns::dds::imu_type(), "imu_writer", shards,
                                  known);
      wns::dds::WearerWriters steps(participant, wns::dds::topic::kSteps, wns::dds::step_type(), "event_writer", shards,
                                    known);
      const int status = sensor_gateway::run_device_input(config, imu, steps, [&](std::function<void()> stop) {
        const std::lock_guard<std::mutex> lock(stop_mutex);
        stop_input = std::move(stop);
        if (stop_requested) stop_input();
      });
      gateway::flush_before_leaving(config, {&steps, &imu});
      return status;
    } catch (const wns::dds::DdsError& e) {
      service::log_error(e.what());
      return service::kExitDds;
    } catch (const service::ConfigError& e) {
      std::cerr << "wns-sensor-gateway: " << e.what() << "\n";
      return service::kExitConfig;
    }
  }

  gateway::SimSetup setup;
  try {
    setup = gateway::load_sim(config);
  } catch (const service::ConfigError& e) {
    std::cerr << "wns-sensor-gateway: " << e.what() << "\n";
    return service::kExitConfig;
  }
  return gateway::run_gateway(
      config, setup, wns::dds::topic::kSteps, wns::dds::step_type(), gateway::schedule_steps(setup.wearers), "steps",
      [&](wns::dds::WearerWriters& writers, const gateway::Scheduled& item) {
        const sim::SimulatedWearer& w = setup.wearers[item.wearer];
        msg::StepEvent m = wns::dds::to_msg(w.device_id, setup.scenario.gps_week, w.data.steps[item.index]);
        return static_cast<bool>(writers.for_device(w.device_id)->write(&m));
      });
}

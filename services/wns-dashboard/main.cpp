// wns-dashboard: subscribes to the poses, fusion status, steps and GNSS
// epochs over DDS and serves them on one port: the Foxglove WebSocket
// protocol (JSON messages with JSON Schemas, the poses also as
// foxglove.LocationFix) and a built-in page that draws every wearer.
#include "channels.hpp"
#include "json_convert.hpp"
#include "options.hpp"
#include "page_asset.hpp"
#include "server.hpp"
#include "smoothed_track.hpp"

#include "wns/dds/participant.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/notify.hpp"
#include "wns/service/shutdown.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
using namespace wns;

namespace {

std::uint64_t now_unix_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

/// Takes every available sample of a reader and hands its JSON forms to the server.
class Bridge {
 public:
  Bridge(const wns::dds::DdsOptions& dds_options, const dashboard::BridgeOptions& options, dashboard::Server& server)
      : participant_(dds_options), options_(options), server_(server) {
    poses_ = participant_.reader(wns::dds::topic::kPose, wns::dds::pose_type(), "pose_reader");
    status_ = participant_.reader(wns::dds::topic::kStatus, wns::dds::status_type(), "pose_reader");
    if (options.steps) steps_ = participant_.reader(wns::dds::topic::kSteps, wns::dds::step_type(), "event_reader");
    if (options.gnss_epochs) gnss_ = participant_.reader(wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_reader");
    for (fdds::DataReader* r : {poses_, status_, steps_, gnss_}) {
      if (r == nullptr) continue;
      r->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
      waitset_.attach_condition(r->get_statuscondition());
    }
    waitset_.attach_condition(stop_);
  }

  void request_stop() { stop_.set_trigger_value(true); }

  void run(service::WatchdogPing& watchdog) {
    const auto start = std::chrono::steady_clock::now();
    while (!stop_.get_trigger_value()) {
      // The loop is alive: systemd's watchdog hears from it each time round (0.2 s at most).
      watchdog.kick();
      fdds::ConditionSeq active;
      waitset_.wait(active, eprosima::fastrtps::Duration_t(0.2));
      drain<wns::msg::NavPose>(poses_, [this](const wns::msg::NavPose& p, std::uint64_t t) {
        server_.publish(dashboard::kPoseChannel, p.device_id().to_string(), dashboard::pose_to_json(p).dump(), t);
        server_.add_history(dashboard::kHistoryChannel, p.device_id().to_string(),
                            dashboard::pose_history_point(p).dump(), t);
        server_.publish(dashboard::kLocationFixChannel, p.device_id().to_string(),
                        dashboard::pose_to_location_fix(p, options_.leap_seconds, options_.up_variance_m2).dump(), t);
      });
      drain<wns::msg::FusionStatus>(status_, [this](const wns::msg::FusionStatus& s, std::uint64_t t) {
        server_.publish(dashboard::kStatusChannel, s.device_id().to_string(), dashboard::status_to_json(s).dump(), t);
      });
      drain<wns::msg::StepEvent>(steps_, [this](const wns::msg::StepEvent& s, std::uint64_t t) {
        server_.publish(dashboard::kStepChannel, s.device_id().to_string(), dashboard::step_to_json(s).dump(), t);
      });
      drain<wns::msg::GnssEpoch>(gnss_, [this](const wns::msg::GnssEpoch& e, std::uint64_t t) {
        server_.publish(dashboard::kGnssChannel, e.device_id().to_string(), dashboard::gnss_epoch_to_json(e).dump(), t);
      });
      if (options_.exit_after_s > 0.0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options_.exit_after_s) {
        break;
      }
    }
  }

 private:
  template <class Sample, class Handler>
  void drain(fdds::DataReader* reader, Handler handle) {
    if (reader == nullptr) return;
    Sample sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) handle(sample, now_unix_ns());
    }
  }

  wns::dds::Participant participant_;
  dashboard::BridgeOptions options_;
  dashboard::Server& server_;
  fdds::DataReader* poses_ = nullptr;
  fdds::DataReader* status_ = nullptr;
  fdds::DataReader* steps_ = nullptr;
  fdds::DataReader* gnss_ = nullptr;
  fdds::WaitSet waitset_;
  fdds::GuardCondition stop_;
};

/// The smoothed recording's tracks onto wns_smoothed_track; a bad file is logged and the dashboard serves on.
void load_smoothed(const std::string& path, dashboard::Server& server) {
  if (path.empty()) return;
  const dashboard::SmoothedLoad load = dashboard::load_smoothed_recording(path, server, dashboard::kSmoothedChannel);
  for (const std::string& p : load.problems) service::log_error(p);
  service::log_info(path + ": " + std::to_string(load.poses) + " smoothed poses for the page, " +
                    std::to_string(load.rejected) + " rejected" +
                    (load.ok ? "" : "; the file was not read to its end"));
}

}  // namespace

int main(int argc, char** argv) {
  service::Config config;
  service::add_common_keys(config);
  dashboard::add_keys(config);
  const service::CliSpec spec{
      "wns-dashboard",
      "Bridges the poses, fusion status, steps and GNSS epochs from DDS to the Foxglove WebSocket protocol "
      "(subprotocol foxglove.websocket.v1, JSON messages, poses also as foxglove.LocationFix) and serves a "
      "built-in page (GET /) that draws every wearer's track; GET /stats gives the counters.",
      {{"--port", "dashboard.port"},
       {"--address", "dashboard.address"},
       {"--exit-after", "dashboard.exit_after_s"},
       {"--smoothed", "dashboard.smoothed_recording"}}};
  const int parsed = service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;
  const dashboard::BridgeOptions bridge_options = dashboard::bridge_options(config);

  std::unique_ptr<Bridge> bridge;
  service::ShutdownSignals signals([&bridge](int sig) {
    service::log_info("signal " + std::to_string(sig) + ": stopping");
    if (bridge) bridge->request_stop();
  });
  dashboard::Server server(dashboard::server_options(config),
                           dashboard::dashboard_channels(bridge_options.steps, bridge_options.gnss_epochs),
                           dashboard::kPageHtml);
  try {
    server.start();
  } catch (const std::exception& e) {
    service::log_error(e.what());
    return service::kExitConfig;
  }
  load_smoothed(config.get_string("dashboard.smoothed_recording"), server);
  try {
    bridge = std::make_unique<Bridge>(wns::dds::dds_options(config), bridge_options, server);
  } catch (const wns::dds::DdsError& e) {
    service::log_error(e.what());
    return service::kExitDds;
  }
  std::printf("wns-dashboard: listening on http://%s:%u/\n", config.get_string("dashboard.address").c_str(),
              static_cast<unsigned>(server.port()));
  std::fflush(stdout);
  const service::Notifier& notifier = service::systemd_notifier();
  service::WatchdogPing watchdog(notifier);
  notifier.ready("serving http://" + config.get_string("dashboard.address") + ":" + std::to_string(server.port()) +
                 "/");
  bridge->run(watchdog);
  notifier.stopping();
  bridge.reset();
  server.stop();
  const dashboard::ServerStats s = server.stats();
  service::log_info("published " + std::to_string(s.published) + ", frames sent " + std::to_string(s.frames_sent) +
                    ", dropped " + std::to_string(s.frames_dropped) + ", bad requests " +
                    std::to_string(s.bad_requests) + ", clients " + std::to_string(s.clients_total));
  return service::kExitOk;
}

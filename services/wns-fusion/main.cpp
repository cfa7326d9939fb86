// wns-fusion: subscribes to step events and GNSS epochs, runs the tightly
// coupled filter per wearer, publishes NavPose once per step and
// FusionStatus per wearer at a fixed period.
#include "options.hpp"

#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/notify.hpp"
#include "wns/service/shutdown.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>

namespace fdds = eprosima::fastdds::dds;
using namespace wns;
using service::log_info;
using service::log_warn;

namespace {

using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

struct Counters {
  std::uint64_t steps = 0;
  std::uint64_t epochs = 0;
  std::uint64_t rejected = 0;
  std::uint64_t poses = 0;
};

class FusionNode {
 public:
  FusionNode(const wns::dds::DdsOptions& dds_options, fusion::EngineOptions engine_options)
      : participant_(dds_options), engine_(std::move(engine_options)) {
    steps_ = participant_.reader(wns::dds::topic::kSteps, wns::dds::step_type(), "event_reader");
    gnss_ = participant_.reader(wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_reader");
    poses_ = participant_.writer(wns::dds::topic::kPose, wns::dds::pose_type(), "pose_writer");
    status_ = participant_.writer(wns::dds::topic::kStatus, wns::dds::status_type(), "pose_writer");
    for (fdds::DataReader* r : {steps_, gnss_}) {
      fdds::StatusMask mask = fdds::StatusMask::data_available();
      mask << fdds::StatusMask::liveliness_changed();
      mask << fdds::StatusMask::requested_deadline_missed();
      r->get_statuscondition().set_enabled_statuses(mask);
      waitset_.attach_condition(r->get_statuscondition());
    }
    waitset_.attach_condition(stop_);
  }

  void request_stop() { stop_.set_trigger_value(true); }

  /// Runs until a stop request (or idle_exit_s without input once input came).
  /// The systemd watchdog is pinged from this loop (and only from it), which
  /// comes round at least once per ping period.
  void run(double status_period_s, double idle_exit_s, service::WatchdogPing& watchdog) {
    using clock = std::chrono::steady_clock;
    const double ping_period_s = std::max(std::chrono::duration<double>(watchdog.period()).count(), 0.001);
    // Statuses go out in kSlices slices over the period, each wearer once per period.
    const double slice_period_s = status_period_s / kSlices;
    auto next_status = clock::now() + std::chrono::duration<double>(slice_period_s);
    auto last_input = clock::now();
    bool had_input = false;
    while (!stop_.get_trigger_value()) {
      fdds::ConditionSeq active;
      const auto wait = std::chrono::duration<double>(next_status - clock::now()).count();
      const eprosima::fastrtps::Duration_t timeout(std::clamp(wait, 0.001, ping_period_s));
      waitset_.wait(active, timeout);
      watchdog.kick();
      const std::uint64_t before = counters_.steps + counters_.epochs;
      drain_epochs();
      drain_steps();
      check_liveliness();
      if (counters_.steps + counters_.epochs != before) {
        last_input = clock::now();
        had_input = true;
      }
      if (clock::now() >= next_status) {
        if (slice_ == 0) service::systemd_notifier().status(summary());
        publish_status(slice_);
        slice_ = (slice_ + 1) % kSlices;
        next_status += std::chrono::duration<double>(slice_period_s);
        if (next_status < clock::now()) next_status = clock::now() + std::chrono::duration<double>(slice_period_s);
      }
      if (idle_exit_s > 0.0 && had_input &&
          std::chrono::duration<double>(clock::now() - last_input).count() > idle_exit_s) {
        log_info("no input for " + std::to_string(idle_exit_s) + " s: leaving");
        break;
      }
    }
    publish(engine_.flush());
    for (std::size_t i = 0; i < kSlices; ++i) publish_status(i);
    // Reliable writers: give the readers time to acknowledge the last poses before the participant goes.
    poses_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2.0));
    status_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1.0));
    log_info(summary());
  }

 private:
  std::string summary() const {
    return "steps " + std::to_string(counters_.steps) + ", epochs " + std::to_string(counters_.epochs) +
           ", rejected samples " + std::to_string(counters_.rejected) + ", poses " + std::to_string(counters_.poses) +
           ", wearers " + std::to_string(engine_.wearers());
  }

  void drain_steps() {
    msg::StepEvent m;
    fdds::SampleInfo info;
    while (steps_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      nav::StepEvent s;
      const std::string id = m.device_id().to_string();
      const std::string problem = wns::dds::from_msg(m, s);
      if (!problem.empty()) {
        ++counters_.rejected;
        log_warn("step from " + id + " rejected: " + problem);
        engine_.reject(id, true, "malformed step: " + problem);
        continue;
      }
      ++counters_.steps;
      week_[id] = m.gps_week();
      step_instances_[info.instance_handle] = id;
      publish(engine_.add_step(id, s));
    }
  }

  void drain_epochs() {
    msg::GnssEpoch m;
    fdds::SampleInfo info;
    while (gnss_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      nav::GnssEpoch e;
      const std::string id = m.device_id().to_string();
      const std::string problem = wns::dds::from_msg(m, e);
      if (!problem.empty()) {
        ++counters_.rejected;
        log_warn("GNSS epoch from " + id + " rejected: " + problem);
        engine_.reject(id, false, "malformed epoch: " + problem);
        continue;
      }
      ++counters_.epochs;
      week_[id] = m.gps_week();
      epoch_instances_[info.instance_handle] = id;
      publish(engine_.add_epoch(id, e));
    }
  }

  void check_liveliness() {
    const std::pair<fdds::DataReader*, const char*> readers[] = {{steps_, "sensor"}, {gnss_, "GNSS"}};
    for (const auto& [reader, name] : readers) {
      fdds::LivelinessChangedStatus st;
      reader->get_liveliness_changed_status(st);
      if (st.not_alive_count_change > 0) log_warn(std::string(name) + " gateway lost (alive writers: " + std::to_string(st.alive_count) + ")");
      if (st.alive_count_change > 0) log_info(std::string(name) + " gateway alive (alive writers: " + std::to_string(st.alive_count) + ")");
    }
    check_deadline(steps_, "step");
    check_deadline(gnss_, "GNSS epoch");
  }

  // The QoS deadline (deploy/dds/wns-qos.xml) of a wearer's steps or epochs
  // passed without a sample: said in the log and in that wearer's status.
  void check_deadline(fdds::DataReader* reader, const std::string& what) {
    fdds::RequestedDeadlineMissedStatus st;
    reader->get_requested_deadline_missed_status(st);
    if (st.total_count_change <= 0) return;
    fdds::DataReaderQos qos = reader->get_qos();
    const double period_s = qos.deadline().period.seconds + qos.deadline().period.nanosec * 1e-9;
    // The wearer of the instance, as its samples named it (get_key_value is not implemented in Fast DDS 2.9).
    const auto& instances = what == "step" ? step_instances_ : epoch_instances_;
    const auto it = instances.find(st.last_instance_handle);
    const std::string id = it == instances.end() ? std::string("an unknown wearer") : it->second;
    const std::string why = "deadline missed: no " + what + " for " + std::to_string(period_s).substr(0, 4) + " s";
    engine_.warn(id, why);
    log_warn(id + ": " + why + " (" + std::to_string(st.total_count) + " misses on this topic)");
  }

  void publish(const std::vector<fusion::Pose>& poses) {
    for (const fusion::Pose& p : poses) {
      msg::NavPose m = wns::dds::to_msg(week_[p.device_id], p);
      poses_->write(&m);
      ++counters_.poses;
    }
  }

  void publish_status(std::size_t slice) {
    for (const fusion::Status& s : engine_.status(slice, kSlices)) {
      msg::FusionStatus m = wns::dds::to_msg(s);
      status_->write(&m);
    }
  }

  wns::dds::Participant participant_;
  fusion::Engine engine_;
  fdds::DataReader* steps_ = nullptr;
  fdds::DataReader* gnss_ = nullptr;
  fdds::DataWriter* poses_ = nullptr;
  fdds::DataWriter* status_ = nullptr;
  fdds::WaitSet waitset_;
  fdds::GuardCondition stop_;
  std::map<std::string, std::uint16_t> week_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string> step_instances_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string> epoch_instances_;
  Counters counters_;
  static constexpr std::size_t kSlices = 10;
  std::size_t slice_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  service::Config config;
  service::add_common_keys(config);
  fusion_service::add_keys(config);
  const service::CliSpec spec{
      "wns-fusion",
      "Runs the tightly coupled WNS/GPS filter for every wearer seen on the step and GNSS topics and "
      "publishes each wearer's pose once per step (wns_nav_pose) and its health (wns_fusion_status).",
      {{"--scenario", "scenario"}, {"--variant", "filter.variant"}, {"--exit-after-idle", "run.exit_after_idle_s"}}};
  const int parsed = service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  fusion::EngineOptions options;
  try {
    options = fusion_service::engine_options(config);
  } catch (const service::ConfigError& e) {
    std::cerr << "wns-fusion: " << e.what() << "\n";
    return service::kExitConfig;
  }
  std::unique_ptr<FusionNode> node;
  service::ShutdownSignals signals([&node](int sig) {
    log_info("signal " + std::to_string(sig) + ": stopping");
    if (node) node->request_stop();
  });
  try {
    node = std::make_unique<FusionNode>(wns::dds::dds_options(config), options);
  } catch (const wns::dds::DdsError& e) {
    service::log_error(e.what());
    return service::kExitDds;
  }
  log_info(std::string("running, filter ") + config.get_string("filter.variant"));
  // Ready: the readers and writers exist.
  const service::Notifier& notifier = service::systemd_notifier();
  service::WatchdogPing watchdog(notifier);
  notifier.ready(std::string("running, filter ") + config.get_string("filter.variant"));
  node->run(config.get_double("fusion.status_period_s"), config.get_double("run.exit_after_idle_s"), watchdog);
  notifier.stopping();
  node.reset();
  return service::kExitOk;
}

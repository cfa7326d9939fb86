// wns-fusion: subscribes to step events and GNSS epochs, runs the tightly
// coupled filter per wearer, publishes NavPose once per step and
// FusionStatus per wearer at a fixed period. With fusion.instance_id set it
// shares the wearers with the other instances it hears (heartbeats on
// wns_fusion_member): it runs the wearers rendezvous hashing gives it,
// publishes a checkpoint of each after every step (wns_fusion_checkpoint),
// and holds the others' checkpoints and inputs to take them over when their
// instance goes. With dds.shards > 0 (the default) it owns whole shards and
// subscribes to the partitions of its own shards only: DDS delivers it the
// inputs of its own wearers, and a takeover gets the steps and epochs after
// the checkpoint from the gateways' transient-local history.
#include "options.hpp"

#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/dds/shards.hpp"
#include "wns/fusion/membership.hpp"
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
#include <limits>
#include <map>
#include <optional>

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
  std::uint64_t checkpoints_sent = 0;
  std::uint64_t checkpoints_rejected = 0;
  std::uint64_t taken_over = 0;
  std::uint64_t week_mismatches = 0;  ///< steps of another GPS week than their wearer's epochs
};

using clock_type = std::chrono::steady_clock;

class FusionNode {
 public:
  FusionNode(const wns::dds::DdsOptions& dds_options, fusion::EngineOptions engine_options,
             fusion_service::ShareOptions share)
      : participant_(dds_options),
        engine_(std::move(engine_options)),
        share_(std::move(share)),
        shards_(share_.enabled() ? dds_options.shards : 0) {
    if (shards_ > 0) {
      // Publishers that do not shard (wns-replay, other tools) in the default
      // partition: their wearers are filtered by owner here, as without shards.
      steps_ = participant_.reader_in("", wns::dds::topic::kSteps, wns::dds::step_type(), "event_reader");
      gnss_ = participant_.reader_in("", wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_reader");
    } else {
      steps_ = participant_.reader(wns::dds::topic::kSteps, wns::dds::step_type(), "event_reader");
      gnss_ = participant_.reader(wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_reader");
    }
    poses_ = participant_.writer(wns::dds::topic::kPose, wns::dds::pose_type(), "pose_writer");
    status_ = participant_.writer(wns::dds::topic::kStatus, wns::dds::status_type(), "pose_writer");
    if (share_.enabled()) {
      membership_.emplace(share_.instance_id, share_.member_timeout_s, shards_);
      members_in_ = participant_.reader(wns::dds::topic::kMembers, wns::dds::member_type(), "share_reader");
      members_out_ = participant_.writer(wns::dds::topic::kMembers, wns::dds::member_type(), "share_writer");
      checkpoints_in_ = participant_.reader(wns::dds::topic::kCheckpoints, wns::dds::checkpoint_type(), "share_reader");
      checkpoints_out_ =
          participant_.writer(wns::dds::topic::kCheckpoints, wns::dds::checkpoint_type(), "share_writer");
      // Heartbeats wake the loop. Checkpoints do not: the reader keeps each
      // wearer's newest (KEEP_LAST 1), which is all a takeover needs, and the
      // loop takes them every half heartbeat period and before any
      // reassignment, instead of waking for each of the others' thousands a second.
      members_in_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
      waitset_.attach_condition(members_in_->get_statuscondition());
      // Until it has heard the others for one member timeout, a new instance runs no wearer.
      engine_.reassign([](const std::string&) { return false; });
    }
    for (fdds::DataReader* r : {steps_, gnss_}) attach_input(r);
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
      const double longest_s = membership_ ? std::min(ping_period_s, share_.heartbeat_period_s / 2) : ping_period_s;
      const eprosima::fastrtps::Duration_t timeout(std::clamp(wait, 0.001, longest_s));
      waitset_.wait(active, timeout);
      watchdog.kick();
      const std::uint64_t before = counters_.steps + counters_.epochs;
      if (membership_) share_inputs();
      drain_epochs();
      drain_steps();
      if (membership_) share_outputs(false);
      check_liveliness(active);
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
    if (membership_) share_outputs(true);
    // Reliable writers: give the readers time to acknowledge the last poses before the participant goes.
    poses_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2.0));
    status_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1.0));
    if (membership_) {
      checkpoints_out_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1.0));
      members_out_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1.0));
    }
    log_info(summary());
  }

 private:
  std::string summary() const {
    std::string s = "steps " + std::to_string(counters_.steps) + ", epochs " + std::to_string(counters_.epochs) +
                    ", rejected samples " + std::to_string(counters_.rejected) + ", poses " +
                    std::to_string(counters_.poses) + ", wearers " + std::to_string(engine_.wearers());
    if (counters_.week_mismatches > 0)
      s += ", steps of another week than their epochs " + std::to_string(counters_.week_mismatches);
    if (membership_) {
      s += ", on standby " + std::to_string(engine_.standby_wearers()) + ", taken over " +
           std::to_string(counters_.taken_over) + ", checkpoints sent " + std::to_string(counters_.checkpoints_sent) +
           ", checkpoints rejected " + std::to_string(counters_.checkpoints_rejected) + ", standby inputs dropped " +
           std::to_string(engine_.standby_dropped()) + ", repeated poses suppressed " +
           std::to_string(engine_.repeats_suppressed()) + ", inputs already in their checkpoint " +
           std::to_string(engine_.inputs_in_checkpoint());
      if (shards_ > 0) s += ", shards " + std::to_string(shard_readers_.size()) + " of " + std::to_string(shards_);
    }
    return s;
  }

  // The time of this input, and when input came again after a pause of half a member timeout.
  void note_input() {
    const double now = now_s();
    if (now - last_input_s_ > share_.member_timeout_s / 2) {
      input_resumed_s_ = now;
      wait_if_cut_off();
    }
    last_input_s_ = now;
  }

  // Input comes again after a pause while an instance that went silent
  // meanwhile is not yet taken over: this instance may be the one whose link
  // was cut, its wearers run elsewhere meanwhile. Before it takes this input,
  // its wearers go on standby (their checkpoints and the inputs after them),
  // until the takeover rule in share_inputs() lets it run wearers again; they
  // then go on from the newest checkpoint, this instance's or another's, and
  // no step is posed twice (README, "No pose twice").
  void wait_if_cut_off() {
    if (!membership_ || !reassign_pending_ || engine_.wearers() == 0 ||
        membership_->dropped_heard_s() == -std::numeric_limits<double>::infinity()) {
      return;
    }
    const fusion::Reassignment r = engine_.reassign([](const std::string&) { return false; });
    publish(r.poses);
    log_warn("input again after a pause while an instance is silent: this instance's " +
             std::to_string(r.released.size()) + " wearers wait on standby until the instances are settled");
  }

  double now_s() const { return std::chrono::duration<double>(clock_type::now() - started_).count(); }

  // Heartbeats and checkpoints of the other instances, then the ownership
  // they give: wearers move only here, before this round's inputs.
  void share_inputs() {
    const double now = now_s();
    msg::FusionMember member;
    fdds::SampleInfo info;
    while (members_in_->take_next_sample(&member, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::string id = member.instance_id().to_string();
      if (member.leaving()) {
        membership_->left(id);
      } else {
        membership_->heard(id, now);
        if (id != share_.instance_id) other_heard_s_ = now;
      }
    }
    if (membership_->update(now)) reassign_pending_ = true;
    if (now >= share_.member_timeout_s && !settled_) reassign_pending_ = true;
    // Before a reassignment, every checkpoint heard: a takeover goes on from
    // the newest, and the steps in it count as posed.
    if (reassign_pending_ || now - checkpoints_taken_s_ >= share_.heartbeat_period_s / 2) take_checkpoints(now);
    if (now < share_.member_timeout_s) return;  // still listening for the others
    takeover_if_proven(now);
  }

  // The others' checkpoints: each wearer's newest since the last call.
  void take_checkpoints(double now) {
    checkpoints_taken_s_ = now;
    msg::FusionCheckpoint m;
    fdds::SampleInfo info;
    while (checkpoints_in_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || m.instance_id().to_string() == share_.instance_id) continue;
      fusion::Checkpoint c;
      const std::string problem = wns::dds::from_msg(m, c);
      if (!problem.empty()) {
        ++counters_.checkpoints_rejected;
        log_warn("checkpoint of " + m.device_id().to_string() + " from " + m.instance_id().to_string() +
                 " rejected: " + problem);
        continue;
      }
      week_[c.device_id] = m.gps_week();
      engine_.add_checkpoint(c);
    }
  }

  void takeover_if_proven(double now) {
    // An instance that went silent is taken over only once input has come
    // here after its last heartbeat (two heartbeat periods later), and, when
    // the input itself had stopped meanwhile, has come again for a member
    // timeout: else this instance may be the one whose link was cut, and
    // would run every wearer on a held-back burst before hearing the others.
    const double dropped_s = membership_->dropped_heard_s();
    const double after_s = dropped_s + 2.0 * share_.heartbeat_period_s;
    // An instance subscribed to no shard has no input to judge its link by:
    // another member's heartbeat after that time is its proof instead.
    const bool no_input_expected = shards_ > 0 && shard_readers_.empty();
    const bool proof = dropped_s == -std::numeric_limits<double>::infinity() ||
                       (last_input_s_ > after_s &&
                        (input_resumed_s_ <= after_s || now - input_resumed_s_ >= share_.member_timeout_s)) ||
                       (no_input_expected && other_heard_s_ > after_s);
    if (reassign_pending_ && !proof && !deferral_logged_) {
      log_warn("no input since an instance went silent: its wearers are taken over once input comes");
      deferral_logged_ = true;
    }
    if (reassign_pending_ && proof) {
      settled_ = true;
      reassign_pending_ = false;
      deferral_logged_ = false;
      membership_->clear_dropped();
      const fusion::Reassignment r = engine_.reassign([this](const std::string& d) { return membership_->owns(d); });
      counters_.taken_over += r.taken.size();
      publish(r.poses);
      follow_shards();
      std::string alive;
      for (const std::string& a : membership_->alive()) alive += (alive.empty() ? "" : ", ") + a;
      log_info("instances alive: " + alive + "; running " + std::to_string(engine_.wearers()) + " wearers (took " +
               std::to_string(r.taken.size()) + ", handed over " + std::to_string(r.released.size()) + "), " +
               std::to_string(engine_.standby_wearers()) + " on standby");
    }
  }

  // This instance's checkpoints and, when due (or when it leaves), its heartbeat.
  void share_outputs(bool leaving) {
    for (const fusion::Checkpoint& c : engine_.take_checkpoints()) {
      msg::FusionCheckpoint m;
      std::string problem;
      if (!wns::dds::to_msg(share_.instance_id, week_[c.device_id], c, m, &problem)) {
        log_warn(c.device_id + ": no checkpoint sent: " + problem);
        continue;
      }
      checkpoints_out_->write(&m);
      ++counters_.checkpoints_sent;
    }
    const auto now = clock_type::now();
    if (!leaving && now < next_heartbeat_) return;
    next_heartbeat_ = now + std::chrono::duration_cast<clock_type::duration>(
                                std::chrono::duration<double>(share_.heartbeat_period_s));
    msg::FusionMember m;
    m.instance_id(share_.instance_id);
    m.heartbeat(++heartbeats_);
    m.heartbeat_period_s(share_.heartbeat_period_s);
    m.wearers_owned(static_cast<std::uint32_t>(engine_.wearers()));
    m.wearers_standby(static_cast<std::uint32_t>(engine_.standby_wearers()));
    m.leaving(leaving);
    members_out_->write(&m);
  }

  void attach_input(fdds::DataReader* r) {
    fdds::StatusMask mask = fdds::StatusMask::data_available();
    mask << fdds::StatusMask::liveliness_changed();
    mask << fdds::StatusMask::requested_deadline_missed();
    r->get_statuscondition().set_enabled_statuses(mask);
    waitset_.attach_condition(r->get_statuscondition());
  }

  // With shards: after a change of ownership, the readers follow it. A shard
  // this instance no longer owns loses its readers; a shard it took gets new
  // ones, which receive the writers' transient-local history, the inputs after
  // the checkpoints they go on from (older ones the engine skips).
  void follow_shards() {
    if (shards_ == 0) return;
    const std::vector<std::uint32_t> owned = membership_->owned_shards();
    std::size_t left = 0;
    for (auto it = shard_readers_.begin(); it != shard_readers_.end();) {
      if (std::binary_search(owned.begin(), owned.end(), it->first)) {
        ++it;
        continue;
      }
      for (fdds::DataReader* r : {it->second.steps, it->second.gnss}) {
        waitset_.detach_condition(r->get_statuscondition());
        participant_.delete_reader(r);
      }
      it = shard_readers_.erase(it);
      ++left;
    }
    std::size_t taken = 0;
    for (const std::uint32_t k : owned) {
      if (shard_readers_.count(k) > 0) continue;
      const std::string partition = wns::dds::shard_partition(k);
      ShardReaders r;
      r.steps = participant_.reader_in(partition, wns::dds::topic::kSteps, wns::dds::step_type(), "event_reader");
      r.gnss = participant_.reader_in(partition, wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_reader");
      attach_input(r.steps);
      attach_input(r.gnss);
      shard_readers_[k] = r;
      ++taken;
    }
    if (taken + left > 0) {
      log_info("subscribed to " + std::to_string(shard_readers_.size()) + " of " + std::to_string(shards_) +
               " shards (" + std::to_string(taken) + " new, " + std::to_string(left) + " left)");
    }
  }

  void drain_steps() {
    for_each_input_reader(true, [this](fdds::DataReader* r) { drain_steps(r); });
  }

  void drain_epochs() {
    for_each_input_reader(false, [this](fdds::DataReader* r) { drain_epochs(r); });
  }

  void drain_steps(fdds::DataReader* reader) {
    msg::StepEvent m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      nav::StepEvent s;
      const std::string id = m.device_id().to_string();
      const std::string problem = wns::dds::from_msg(m, s);
      if (!problem.empty()) {
        ++counters_.rejected;
        log_warn("step from " + id + " rejected: " + problem);
        engine_.reject(id, wns::fusion::Stream::kSteps, "malformed step: " + problem);
        continue;
      }
      note_week(id, m.gps_week());
      ++counters_.steps;
      note_input();
      week_[id] = m.gps_week();
      step_instances_[info.instance_handle] = id;
      publish(engine_.add_step(id, s));
    }
  }

  // Steps and epochs pair on time of week. A step of another week than the
  // wearer's epochs is counted, and said once per pair of weeks: the sensor
  // gateway's imu.gps_week (inputs whose times carry no week) is not the
  // receiver's. It is not rejected: a wearable that sends GPS time of week
  // pairs rightly whatever week its gateway was told.
  void note_week(const std::string& id, std::uint16_t step_week) {
    const auto epoch_week = epoch_week_.find(id);
    if (epoch_week == epoch_week_.end() || epoch_week->second == step_week) return;
    ++counters_.week_mismatches;
    const std::pair<std::uint16_t, std::uint16_t> weeks{step_week, epoch_week->second};
    if (warned_weeks_[id] == weeks) return;
    warned_weeks_[id] = weeks;
    log_warn(id + ": steps of GPS week " + std::to_string(step_week) + ", epochs of week " +
             std::to_string(epoch_week->second) + ": paired by time of week (the sensor gateway's imu.gps_week is " +
             "not the receiver's week)");
  }

  void drain_epochs(fdds::DataReader* reader) {
    msg::GnssEpoch m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      nav::GnssEpoch e;
      const std::string id = m.device_id().to_string();
      const std::string problem = wns::dds::from_msg(m, e);
      if (!problem.empty()) {
        ++counters_.rejected;
        log_warn("GNSS epoch from " + id + " rejected: " + problem);
        engine_.reject(id, wns::fusion::Stream::kEpochs, "malformed epoch: " + problem);
        continue;
      }
      ++counters_.epochs;
      note_input();
      week_[id] = m.gps_week();
      epoch_week_[id] = m.gps_week();
      epoch_instances_[info.instance_handle] = id;
      publish(engine_.add_epoch(id, e));
    }
  }

  // The gateways' writers (one per shard with shards), summed over this
  // instance's readers of each topic. Only a reader whose condition fired in
  // this pass can have a changed status, so only those are asked, not every
  // shard's reader on every pass; the alive count is summed when one changed.
  void check_liveliness(const fdds::ConditionSeq& active) {
    const auto fired = [&active](fdds::DataReader* r) {
      return std::find(active.begin(), active.end(), static_cast<fdds::Condition*>(&r->get_statuscondition())) !=
             active.end();
    };
    for (const bool steps : {true, false}) {
      int lost = 0;
      int came = 0;
      const auto liveliness = [&lost, &came](fdds::DataReader* r) {
        fdds::LivelinessChangedStatus st;
        r->get_liveliness_changed_status(st);
        lost += st.not_alive_count_change > 0 ? st.not_alive_count_change : 0;
        came += st.alive_count_change > 0 ? st.alive_count_change : 0;
        return st.alive_count;
      };
      for_each_input_reader(steps, [&](fdds::DataReader* r) {
        if (!fired(r)) return;
        liveliness(r);
        check_deadline(r, steps ? "step" : "GNSS epoch");
      });
      if (lost + came == 0) continue;
      int alive = 0;
      for_each_input_reader(steps, [&](fdds::DataReader* r) { alive += liveliness(r); });
      const std::string name = steps ? "sensor" : "GNSS";
      if (lost > 0) log_warn(name + " gateway lost (alive writers: " + std::to_string(alive) + ")");
      if (came > 0) log_info(name + " gateway alive (alive writers: " + std::to_string(alive) + ")");
    }
  }

  // The step (or epoch) readers: the one outside the shards, then each owned shard's.
  template <typename F>
  void for_each_input_reader(bool steps, F f) {
    f(steps ? steps_ : gnss_);
    for (const auto& [k, r] : shard_readers_) f(steps ? r.steps : r.gnss);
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
    engine_.warn_missing(id, what == "step" ? wns::fusion::Stream::kSteps : wns::fusion::Stream::kEpochs, why);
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
  fusion_service::ShareOptions share_;
  std::uint32_t shards_;  ///< dds.shards when sharing, else 0
  struct ShardReaders {
    fdds::DataReader* steps = nullptr;
    fdds::DataReader* gnss = nullptr;
  };
  std::map<std::uint32_t, ShardReaders> shard_readers_;  ///< of the shards this instance owns
  fdds::DataReader* steps_ = nullptr;
  fdds::DataReader* gnss_ = nullptr;
  fdds::DataWriter* poses_ = nullptr;
  fdds::DataWriter* status_ = nullptr;
  fdds::WaitSet waitset_;
  fdds::GuardCondition stop_;
  std::map<std::string, std::uint16_t> week_;        ///< of each wearer's latest input: its poses'
  std::map<std::string, std::uint16_t> epoch_week_;  ///< of each wearer's latest epoch
  std::map<std::string, std::pair<std::uint16_t, std::uint16_t>> warned_weeks_;  ///< step and epoch weeks said
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string> step_instances_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::string> epoch_instances_;
  Counters counters_;
  std::optional<fusion::Membership> membership_;
  fdds::DataReader* members_in_ = nullptr;
  fdds::DataWriter* members_out_ = nullptr;
  fdds::DataReader* checkpoints_in_ = nullptr;
  fdds::DataWriter* checkpoints_out_ = nullptr;
  clock_type::time_point started_ = clock_type::now();
  clock_type::time_point next_heartbeat_ = started_;
  std::uint64_t heartbeats_ = 0;
  bool settled_ = false;
  bool reassign_pending_ = false;
  bool deferral_logged_ = false;
  double last_input_s_ = -1e300;         ///< now_s() of the latest step or epoch taken
  double input_resumed_s_ = -1e300;      ///< now_s() when input came after a pause
  double other_heard_s_ = -1e300;        ///< now_s() of the latest heartbeat of another instance
  double checkpoints_taken_s_ = -1e300;  ///< now_s() when the checkpoints were last taken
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
      "publishes each wearer's pose once per step (wns_nav_pose) and its health (wns_fusion_status). "
      "Without a scenario or start point a wearer starts from its walk (start.from). A real walk from a "
      "handheld receiver and IMU, as wns-fuse runs it: --tuning handheld --set fusion.reorder_window_s=30 "
      "(with the GNSS gateway's ubx.navigation=whole-log for a UBX file, the same measurements as wns-fuse).",
      {{"--scenario", "scenario"},
       {"--variant", "filter.variant"},
       {"--tuning", "filter.tuning"},
       {"--exit-after-idle", "run.exit_after_idle_s"}}};
  const int parsed = service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  fusion::EngineOptions options;
  fusion_service::ShareOptions share;
  try {
    options = fusion_service::engine_options(config);
    share = fusion_service::share_options(config);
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
    node = std::make_unique<FusionNode>(wns::dds::dds_options(config), options, share);
  } catch (const wns::dds::DdsError& e) {
    service::log_error(e.what());
    return service::kExitDds;
  }
  if (config.get_string("filter.tuning") == "handheld" && options.reorder_window_s == 0.0) {
    log_warn("fusion.reorder_window_s is 0: steps and epochs go to the filter in the order they arrive; two "
             "gateways replaying files (or any lag between them) want a few seconds to give the time order");
  }
  log_info(std::string("running, filter ") + config.get_string("filter.variant") +
           (share.enabled() ? ", sharing the wearers as " + share.instance_id : std::string()));
  // Ready: the readers and writers exist.
  const service::Notifier& notifier = service::systemd_notifier();
  service::WatchdogPing watchdog(notifier);
  notifier.ready(std::string("running, filter ") + config.get_string("filter.variant"));
  node->run(config.get_double("fusion.status_period_s"), config.get_double("run.exit_after_idle_s"), watchdog);
  notifier.stopping();
  node.reset();
  return service::kExitOk;
}

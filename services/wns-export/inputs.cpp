#include "inputs.hpp"

#include "pose_convert.hpp"

#include "wns/mcap/reader.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cstring>
#include <map>

namespace wns::exporter {

namespace {

constexpr std::size_t kMaxWarnings = 20;

void warn(InputReport& r, const std::string& what) {
  if (r.warnings.size() < kMaxWarnings) r.warnings.push_back(what);
}

bool decode_pose(const std::uint8_t* data, std::size_t size, msg::NavPose& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  msg::NavPosePubSubType type;
  try {
    return type.deserialize(&payload, &out);
  } catch (...) {  // fastcdr throws on a payload shorter than its fields
    return false;
  }
}

// Adds a decoded pose, or counts it as bad or filtered.
void add_pose(const msg::NavPose& m, const std::set<std::string>& devices, exports::TrackSet& tracks,
              InputReport& report, const std::string& where) {
  const std::string id = m.device_id().to_string();
  if (!devices.empty() && devices.count(id) == 0) {
    ++report.filtered;
    return;
  }
  const exports::TrackPoint p = to_track_point(m);
  if (const std::string problem = exports::check_point(p); !problem.empty()) {
    ++report.bad;
    warn(report, where + " from " + id + " rejected: " + problem);
    return;
  }
  tracks.add(id, p);
  ++report.poses;
}

}  // namespace

void read_recording(const std::string& path, const std::set<std::string>& devices, exports::TrackSet& tracks,
                    InputReport& report) {
  const std::string pose_topic = dds::topic::kPose;
  const std::string pose_type = dds::pose_type();
  mcap::Reader reader = mcap::Reader::open_file(path);
  std::map<std::uint16_t, bool> is_pose;  // by channel id
  std::uint64_t index = 0;
  mcap::ScanOptions scan_options;
  scan_options.recover = true;  // stop at the damage with every message of the complete chunks before it
  const mcap::ScanResult scan = reader.scan(
      [&](const mcap::Channel& ch, const mcap::MessageView& m) {
        ++index;
        auto it = is_pose.find(ch.id);
        if (it == is_pose.end()) {
          bool pose = ch.topic == pose_topic;
          const auto schema = reader.schemas().find(ch.schema_id);
          if (pose &&
              (schema == reader.schemas().end() || schema->second.name != pose_type || ch.message_encoding != "cdr")) {
            warn(report, path + ": channel " + std::to_string(ch.id) + " (" + ch.topic + ") does not hold cdr " +
                             pose_type + ": skipped");
            pose = false;
          }
          it = is_pose.emplace(ch.id, pose).first;
        }
        if (!it->second) {
          ++report.other;
          return;
        }
        const std::string where = path + ": message " + std::to_string(index) + " (log time " +
                                  std::to_string(m.log_time_ns) + " ns)";
        msg::NavPose pose;
        if (!decode_pose(m.data, m.size, pose)) {
          ++report.bad;
          warn(report, where + ": does not decode as " + pose_type);
          return;
        }
        add_pose(pose, devices, tracks, report, where);
      },
      scan_options);
  report.problem = scan.problem;
  report.lost_hint = scan.messages_lost_hint;
}

void read_live(const LiveOptions& options, const std::set<std::string>& devices, exports::TrackSet& tracks,
               InputReport& report, const std::atomic<bool>& stop) {
  namespace fdds = eprosima::fastdds::dds;
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  dds::Participant participant(options.dds);
  fdds::DataReader* reader = participant.reader(dds::topic::kPose, dds::pose_type(), "pose_reader");
  reader->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  fdds::WaitSet waitset;
  waitset.attach_condition(reader->get_statuscondition());
  auto last = std::chrono::steady_clock::now();
  std::uint64_t sample_no = 0;
  while (!stop.load()) {
    fdds::ConditionSeq active;
    waitset.wait(active, eprosima::fastrtps::Duration_t(0.2));  // short, so stop is seen promptly
    msg::NavPose m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++sample_no;
      add_pose(m, devices, tracks, report, "live sample " + std::to_string(sample_no));
      last = std::chrono::steady_clock::now();
      if (options.samples > 0 && report.poses >= options.samples) return;
    }
    if (options.timeout_s > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() > options.timeout_s) {
      return;
    }
  }
}

}  // namespace wns::exporter

#include "smoothed_track.hpp"

#include "json_convert.hpp"

#include "wns/dds/participant.hpp"
#include "wns/mcap/reader.hpp"

#include "wnsPubSubTypes.h"

#include <cstring>

namespace wns::dashboard {

namespace {

constexpr std::size_t kProblemsKept = 5;

bool decode_pose(const mcap::MessageView& m, wns::msg::NavPose& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.size));
  if (m.size > 0) std::memcpy(payload.data, m.data, m.size);
  payload.length = static_cast<std::uint32_t>(m.size);
  wns::msg::NavPosePubSubType type;
  try {
    return type.deserialize(&payload, &out);
  } catch (...) {  // fastcdr throws on a payload shorter than its fields
    return false;
  }
}

}  // namespace

SmoothedLoad load_smoothed_recording(const std::string& path, Server& server, std::uint32_t channel_id) {
  SmoothedLoad load;
  try {
    mcap::Reader reader = mcap::Reader::open_file(path);
    std::uint64_t index = 0;
    reader.scan([&](const mcap::Channel& ch, const mcap::MessageView& m) {
      ++index;
      if (ch.topic != wns::dds::topic::kPose || ch.message_encoding != "cdr") return;
      wns::msg::NavPose pose;
      if (!decode_pose(m, pose)) {
        ++load.rejected;
        if (load.problems.size() < kProblemsKept)
          load.problems.push_back(path + ": message " + std::to_string(index) + " on " + ch.topic +
                                  " does not decode as wns::msg::NavPose");
        return;
      }
      server.add_history(channel_id, pose.device_id().to_string(), pose_history_point(pose).dump(), m.log_time_ns);
      ++load.poses;
    });
    load.ok = true;
  } catch (const mcap::McapError& e) {
    load.problems.push_back(e.what());
  }
  return load;
}

}  // namespace wns::dashboard

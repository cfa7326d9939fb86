// The Foxglove channels the dashboard advertises, one per bridged DDS topic,
// plus the poses again as foxglove.LocationFix for map panels.
#pragma once

#include "foxglove.hpp"

#include <cstdint>
#include <vector>

namespace wns::dashboard {

enum ChannelId : std::uint32_t {
  kPoseChannel = 1,         ///< wns_nav_pose, schema wns.msg.NavPose
  kLocationFixChannel = 2,  ///< wns_location_fix, schema foxglove.LocationFix
  kStatusChannel = 3,       ///< wns_fusion_status, schema wns.msg.FusionStatus
  kStepChannel = 4,         ///< wns_step_event, schema wns.msg.StepEvent
  kGnssChannel = 5,         ///< wns_gnss_epoch, schema wns.dashboard.GnssEpochSummary
  kHistoryChannel = 6,      ///< wns_track_history, schema wns.dashboard.TrackHistory (sent on subscribe)
  kSmoothedChannel = 7,     ///< wns_smoothed_track: the same for a smoothed recording's tracks
};

constexpr const char* kLocationFixTopic = "wns_location_fix";
constexpr const char* kHistoryTopic = "wns_track_history";
constexpr const char* kSmoothedTopic = "wns_smoothed_track";

std::vector<Channel> dashboard_channels(bool with_steps, bool with_gnss_epochs);

}  // namespace wns::dashboard

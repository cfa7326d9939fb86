#include "channels.hpp"

#include "json_convert.hpp"

#include "wns/dds/participant.hpp"

namespace wns::dashboard {

std::vector<Channel> dashboard_channels(bool with_steps, bool with_gnss_epochs) {
  std::vector<Channel> c{
      {kPoseChannel, wns::dds::topic::kPose, "json", "wns.msg.NavPose", pose_schema(), "jsonschema"},
      {kLocationFixChannel, kLocationFixTopic, "json", "foxglove.LocationFix", location_fix_schema(), "jsonschema"},
      {kStatusChannel, wns::dds::topic::kStatus, "json", "wns.msg.FusionStatus", status_schema(), "jsonschema"},
      {kHistoryChannel, kHistoryTopic, "json", "wns.dashboard.TrackHistory", track_history_schema(), "jsonschema"},
      {kSmoothedChannel, kSmoothedTopic, "json", "wns.dashboard.TrackHistory", track_history_schema(), "jsonschema"},
  };
  if (with_steps)
    c.push_back({kStepChannel, wns::dds::topic::kSteps, "json", "wns.msg.StepEvent", step_schema(), "jsonschema"});
  if (with_gnss_epochs) {
    c.push_back({kGnssChannel, wns::dds::topic::kGnss, "json", "wns.dashboard.GnssEpochSummary", gnss_epoch_schema(),
                 "jsonschema"});
  }
  return c;
}

}  // namespace wns::dashboard

// The reliable writers' heartbeat periods as deploy/dds/wns-qos.xml gives
// them to a writer created from each profile: a reliable reader asks for a
// lost sample only when a heartbeat comes, so this period bounds how long a
// loss holds a wearer's input back (docs/streaming.md, "DDS QoS").
#include "wns/dds/participant.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <gtest/gtest.h>

#include <string>

namespace {

double heartbeat_period_s(wns::dds::Participant& p, const std::string& topic, const std::string& profile) {
  const eprosima::fastdds::dds::DataWriterQos qos = p.writer(topic, wns::dds::step_type(), profile)->get_qos();
  const auto& period = qos.reliable_writer_qos().times.heartbeatPeriod;
  return period.seconds + period.nanosec * 1e-9;
}

}  // namespace

// Steps, epochs and poses: at most 0.25 s (with it the three-host test's
// longest pose silence under loss was at most 1.6 s against its 2.5 s bound;
// with 3 s it failed), and above 0.1 s, which collapsed an overloaded
// recorder's link with repairs.
// Checkpoints between fusion instances: at most 0.1 s.
TEST(DdsQosProfiles, ReliableWritersHeartbeatOftenEnoughForTheTakeoverBound) {
  wns::dds::DdsOptions o;
  o.profile_files = {WNS_QOS_FILE, WNS_LOOPBACK_FILE};
  o.domain_id = 232;  // apart from the other tests' participants
  wns::dds::Participant p(o);
  for (const char* profile : {"event_writer", "pose_writer"}) {
    const double period_s = heartbeat_period_s(p, std::string("test_qos_") + profile, profile);
    EXPECT_LE(period_s, 0.25) << profile;
    EXPECT_GT(period_s, 0.1) << profile;
  }
  EXPECT_LE(heartbeat_period_s(p, "test_qos_share", "share_writer"), 0.1);
}

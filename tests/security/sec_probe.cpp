// A participant for the security tests: tries to read or to write one topic
// from a given participant profile and prints, one fact a line, what
// happened: whether the endpoint could be created, which remote participants
// authenticated or were refused, which endpoints it matched, what it received.
//
// usage: sec_probe read  PROFILE_FILES PARTICIPANT_PROFILE DOMAIN TOPICS SECONDS
//        sec_probe write PROFILE_FILES PARTICIPANT_PROFILE DOMAIN TOPIC SECONDS SCENARIO DEVICE_ID
// PROFILE_FILES and TOPICS are comma-separated. write publishes run 0 of
// SCENARIO as DEVICE_ID (wns_gnss_epoch or wns_step_event; wns_imu_batch:
// empty batches), 20 samples a second.
// Output lines (TOPIC first on the endpoint lines):
//   TOPIC endpoint created | TOPIC endpoint refused (why)   local access control
//   authorized GUID | unauthorized GUID                     remote participants, PKI-DH
//   participant GUID at T | participant left GUID at T       remote participants announced, gone
// (T: wall-clock seconds, also on the authorized lines)
//   TOPIC matched N                                         remote endpoints matched, at the end
//   TOPIC written N | TOPIC received N                      samples
//   TOPIC device ID                                         each device id received
// Exit status: 0 when it ran (whatever it saw), 2 bad usage, 4 DDS set-up failed.
#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/sim/wearers.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

namespace {

std::string guid_text(const rtps::GUID_t& g) {
  std::ostringstream s;
  s << g;
  return s.str();
}

// Prints from Fast DDS's threads: one line at a time.
std::mutex print_mutex;
void say(const std::string& line) {
  std::lock_guard<std::mutex> lock(print_mutex);
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

// " at SECONDS": the wall-clock time of an event, in the services' log form,
// so that a failed run's discovery can be read beside their logs.
std::string at_now() {
  const double t = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  char text[32];
  std::snprintf(text, sizeof text, " at %.3f", t);
  return text;
}

class Listener : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      say("participant " + guid_text(info.info.m_guid) + at_now());
    } else if (info.status != rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT) {
      say("participant left " + guid_text(info.info.m_guid) + at_now());
    }
  }
  void onParticipantAuthentication(fdds::DomainParticipant*, rtps::ParticipantAuthenticationInfo&& info) override {
    const bool ok = info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT;
    say(std::string(ok ? "authorized " : "unauthorized ") + guid_text(info.guid) + at_now());
  }
};

struct TopicInfo {
  std::string type;
  std::string reader_qos;
  std::string writer_qos;
};

bool topic_info(const std::string& topic, TopicInfo& out) {
  namespace t = wns::dds::topic;
  if (topic == t::kImu) out = {wns::dds::imu_type(), "imu_reader", "imu_writer"};
  else if (topic == t::kSteps) out = {wns::dds::step_type(), "event_reader", "event_writer"};
  else if (topic == t::kGnss) out = {wns::dds::gnss_type(), "event_reader", "event_writer"};
  else if (topic == t::kPose) out = {wns::dds::pose_type(), "pose_reader", "pose_writer"};
  else if (topic == t::kStatus) out = {wns::dds::status_type(), "pose_reader", "pose_writer"};
  else return false;
  return true;
}

// Takes every sample of type T, noting the device ids.
template <typename T>
std::uint64_t take_all(fdds::DataReader* reader, std::set<std::string>& devices) {
  T sample;
  fdds::SampleInfo info;
  std::uint64_t n = 0;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    ++n;
    devices.insert(sample.device_id().to_string());
  }
  return n;
}

std::uint64_t take_any(const std::string& topic, fdds::DataReader* reader, std::set<std::string>& devices) {
  namespace t = wns::dds::topic;
  if (topic == t::kImu) return take_all<wns::msg::ImuBatch>(reader, devices);
  if (topic == t::kSteps) return take_all<wns::msg::StepEvent>(reader, devices);
  if (topic == t::kGnss) return take_all<wns::msg::GnssEpoch>(reader, devices);
  if (topic == t::kPose) return take_all<wns::msg::NavPose>(reader, devices);
  return take_all<wns::msg::FusionStatus>(reader, devices);
}

int run_reader(wns::dds::Participant& participant, const std::vector<std::string>& topics, double seconds) {
  struct Read {
    std::string topic;
    fdds::DataReader* reader = nullptr;
    std::set<std::string> devices;
    std::uint64_t received = 0;
  };
  std::vector<Read> reads;
  for (const std::string& topic : topics) {
    TopicInfo ti;
    topic_info(topic, ti);
    Read r;
    r.topic = topic;
    try {
      r.reader = participant.reader(topic, ti.type, ti.reader_qos);
      say(topic + " endpoint created");
    } catch (const wns::dds::DdsError& e) {
      say(topic + " endpoint refused (" + e.what() + ")");
    }
    reads.push_back(std::move(r));
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    for (Read& r : reads) {
      if (r.reader != nullptr) r.received += take_any(r.topic, r.reader, r.devices);
    }
  }
  for (const Read& r : reads) {
    fdds::SubscriptionMatchedStatus matched;
    if (r.reader != nullptr) r.reader->get_subscription_matched_status(matched);
    say(r.topic + " matched " + std::to_string(matched.total_count));
    say(r.topic + " received " + std::to_string(r.received));
    for (const std::string& d : r.devices) say(r.topic + " device " + d);
  }
  return 0;
}

int run_writer(wns::dds::Participant& participant, const std::string& topic, const TopicInfo& ti, double seconds,
               const std::string& scenario_file, const std::string& device_id) {
  if (topic != wns::dds::topic::kGnss && topic != wns::dds::topic::kSteps && topic != wns::dds::topic::kImu) {
    std::fprintf(stderr, "sec_probe: write takes wns_gnss_epoch, wns_step_event or wns_imu_batch\n");
    return 2;
  }
  const wns::sim::Scenario s = wns::sim::load_scenario(scenario_file);
  const auto wearers = wns::sim::simulated_wearers(s, 1, 0, s.seed, "probe");
  const wns::sim::RunData& d = wearers[0].data;
  fdds::DataWriter* writer = nullptr;
  try {
    writer = participant.writer(topic, ti.type, ti.writer_qos);
    say(topic + " endpoint created");
  } catch (const wns::dds::DdsError& e) {
    say(topic + " endpoint refused (" + e.what() + ")");
  }
  std::uint64_t written = 0;
  std::size_t k = 0;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (writer == nullptr) continue;
    bool ok = false;
    if (topic == wns::dds::topic::kGnss && k < d.epochs.size()) {
      wns::msg::GnssEpoch m = wns::dds::to_msg(device_id, s.gps_week, k, d.epochs[k]);
      ok = writer->write(&m);
    } else if (topic == wns::dds::topic::kSteps && k < d.steps.size()) {
      wns::msg::StepEvent m = wns::dds::to_msg(device_id, s.gps_week, d.steps[k]);
      ok = writer->write(&m);
    } else if (topic == wns::dds::topic::kImu) {
      // An empty batch: what is tested is who may publish and read, not the samples.
      wns::msg::ImuBatch m;
      m.device_id(device_id);
      m.batch_number(k);
      m.gps_week(static_cast<std::uint16_t>(s.gps_week));
      ok = writer->write(&m);
    }
    if (ok) ++written;
    ++k;
  }
  fdds::PublicationMatchedStatus matched;
  if (writer != nullptr) writer->get_publication_matched_status(matched);
  say(topic + " matched " + std::to_string(matched.total_count));
  say(topic + " written " + std::to_string(written));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (!((mode == "read" && argc == 7) || (mode == "write" && argc == 9))) {
    std::fprintf(stderr,
                 "usage: sec_probe read  PROFILE_FILES PARTICIPANT_PROFILE DOMAIN TOPICS SECONDS\n"
                 "       sec_probe write PROFILE_FILES PARTICIPANT_PROFILE DOMAIN TOPIC SECONDS SCENARIO DEVICE_ID\n");
    return 2;
  }
  wns::dds::DdsOptions options;
  std::stringstream files(argv[2]);
  for (std::string f; std::getline(files, f, ',');) {
    if (!f.empty()) options.profile_files.push_back(f);
  }
  options.participant_profile = argv[3];
  options.domain_id = std::atoi(argv[4]);
  std::vector<std::string> topics;
  std::stringstream topic_list(argv[5]);
  for (std::string t; std::getline(topic_list, t, ',');) {
    TopicInfo ti;
    if (!topic_info(t, ti)) {
      std::fprintf(stderr, "sec_probe: unknown topic %s\n", t.c_str());
      return 2;
    }
    topics.push_back(t);
  }
  if (topics.empty() || (mode == "write" && topics.size() != 1)) {
    std::fprintf(stderr, "sec_probe: read takes one or more topics, write one\n");
    return 2;
  }
  const double seconds = std::atof(argv[6]);
  // Fast DDS's own messages (the access control's refusals among them) to
  // stderr, so that stdout holds this probe's lines only, whole.
  auto consumer = std::make_unique<fdds::StdoutErrConsumer>();
  consumer->stderr_threshold(fdds::Log::Kind::Info);
  fdds::Log::ClearConsumers();
  fdds::Log::RegisterConsumer(std::move(consumer));
  Listener listener;
  try {
    wns::dds::Participant participant(options, &listener);
    if (mode == "read") return run_reader(participant, topics, seconds);
    TopicInfo ti;
    topic_info(topics[0], ti);
    return run_writer(participant, topics[0], ti, seconds, argv[7], argv[8]);
  } catch (const wns::dds::DdsError& e) {
    std::fprintf(stderr, "sec_probe: %s\n", e.what());
    return 4;
  }
}

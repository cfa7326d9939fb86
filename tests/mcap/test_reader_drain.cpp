// The recorder's readers over real DDS (loopback profile, a domain of its
// own): the drain thread takes every reliable step of many wearers into the
// queue, in batches, and a queue smaller than the walk holds the rest back in
// the reader (none dropped) until the writing side takes the queue.
#include "reader_drain.hpp"
#include "take_queue.hpp"

#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/dds/raw_topics.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr int kWearers = 60;
constexpr int kSteps = 20;

// A domain per test, apart from the other tests' participants (ctest runs them side by side).
wns::dds::DdsOptions options(int domain_id) {
  wns::dds::DdsOptions o;
  o.profile_files = {WNS_QOS_FILE, WNS_LOOPBACK_FILE};
  o.domain_id = domain_id;
  return o;
}

// Publishes kSteps steps of each of kWearers wearers once the recorder's reader is matched, then takes the
// queue every 50 ms until every step is in or 30 s passed; returns how many were taken.
std::size_t record_walk(int domain_id, std::size_t queue_capacity, wns::record::TakeQueue::Counters& counters) {
  const wns::dds::TopicInfo* steps = wns::dds::find_topic(wns::dds::topic::kSteps);
  EXPECT_NE(steps, nullptr);
  wns::record::TakeQueue queue(queue_capacity, 1);
  wns::dds::RawParticipant recorder(options(domain_id));
  const fdds::DataReaderQos qos = wns::record::recorder_reader_qos(recorder.reader_qos(*steps), 512, 4096);
  wns::record::ReaderDrain drain(0, steps->topic, true, queue);
  fdds::DataReader* reader = recorder.reader(*steps, qos, &drain);
  wns::record::DrainThread drainer({&drain}, {reader}, 0.005);

  wns::dds::Participant gateway(options(domain_id));
  fdds::DataWriter* writer = gateway.writer(wns::dds::topic::kSteps, wns::dds::step_type(), "event_writer");
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  const auto matched = [writer] {
    fdds::PublicationMatchedStatus st;
    writer->get_publication_matched_status(st);
    return st.current_count > 0;
  };
  while (std::chrono::steady_clock::now() < until && !matched()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(matched());
  wns::nav::StepEvent s;
  for (int k = 1; k <= kSteps; ++k) {
    s.index = static_cast<std::uint64_t>(k);
    s.t_s = k * 0.5;
    for (int w = 0; w < kWearers; ++w) {
      wns::msg::StepEvent m = wns::dds::to_msg("wearer-" + std::to_string(w), 2000, s);
      writer->write(&m);
    }
  }
  std::vector<wns::record::Taken> taken;
  const std::size_t want = static_cast<std::size_t>(kWearers) * kSteps;
  while (std::chrono::steady_clock::now() < until && taken.size() < want) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    queue.take_all(taken);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // nothing more comes
  queue.take_all(taken);
  drainer.stop();
  counters = queue.counters();
  return taken.size();
}

}  // namespace

TEST(RecorderDrain, TheDrainThreadTakesEveryStepOfEveryWearerOnce) {
  wns::record::TakeQueue::Counters c;
  EXPECT_EQ(record_walk(226, 100000, c), static_cast<std::size_t>(kWearers) * kSteps);
  EXPECT_EQ(c.dropped_total, 0u);
}

TEST(RecorderDrain, AFullQueueHoldsReliableStepsBackInTheReaderAndDropsNone) {
  wns::record::TakeQueue::Counters c;
  EXPECT_EQ(record_walk(227, 100, c), static_cast<std::size_t>(kWearers) * kSteps);
  EXPECT_EQ(c.dropped_total, 0u);
  // A batch taken while the queue had room may pass its capacity (kept, never dropped), by less than one batch.
  EXPECT_GE(c.peak_depth, 100u);
  EXPECT_LT(c.peak_depth, 100u + 256u);
}

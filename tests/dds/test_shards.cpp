// Wearers by shard over real DDS (loopback profile, a domain of its own):
// the writers publish each wearer into its shard's partition, a reader in one
// shard's partition gets that shard's wearers only, a reader in the default
// partition gets none of them, and the every-partition reader that every
// other subscriber uses gets them all, also from a writer that does not shard.
#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/dds/shards.hpp"
#include "wns/fusion/membership.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

namespace {

constexpr std::uint32_t kShards = 4;
constexpr const char* kTopic = "test_shards_steps";

// A domain per test, apart from the other tests' participants (ctest runs them side by side).
wns::dds::DdsOptions options(int domain_id = 231) {
  wns::dds::DdsOptions o;
  o.profile_files = {WNS_QOS_FILE, WNS_LOOPBACK_FILE};
  o.domain_id = domain_id;
  return o;
}

// Takes what the reader has into `ids`.
void take(fdds::DataReader* r, std::set<std::string>& ids) {
  wns::msg::StepEvent m;
  fdds::SampleInfo info;
  while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) ids.insert(m.device_id().to_string());
  }
}

}  // namespace

TEST(DdsShards, EachShardsReaderGetsItsOwnWearersAndTheEveryPartitionReaderGetsAll) {
  std::vector<std::string> ids;
  for (int i = 0; i < 40; ++i) ids.push_back("wearer-" + std::to_string(i));
  const std::uint32_t k0 = wns::fusion::shard_of(ids[0], kShards);
  std::set<std::string> of_k0;
  for (const std::string& id : ids) {
    if (wns::fusion::shard_of(id, kShards) == k0) of_k0.insert(id);
  }
  ASSERT_GT(of_k0.size(), 2u);
  ASSERT_LT(of_k0.size(), ids.size());

  wns::dds::Participant subscriber(options());
  fdds::DataReader* shard =
      subscriber.reader_in(wns::dds::shard_partition(k0), kTopic, wns::dds::step_type(), "event_reader");
  fdds::DataReader* plain = subscriber.reader_in("", kTopic, wns::dds::step_type(), "event_reader");
  fdds::DataReader* every = subscriber.reader(kTopic, wns::dds::step_type(), "event_reader");

  wns::dds::Participant publisher(options());
  wns::dds::WearerWriters sharded(publisher, kTopic, wns::dds::step_type(), "event_writer", kShards, ids);
  wns::dds::WearerWriters unsharded(publisher, kTopic, wns::dds::step_type(), "event_writer", 0);
  EXPECT_LE(sharded.all().size(), kShards);
  wns::nav::StepEvent s;
  s.t_s = 1.0;
  s.index = 1;
  for (const std::string& id : ids) {
    wns::msg::StepEvent m = wns::dds::to_msg(id, 2000, s);
    ASSERT_EQ(sharded.for_device(id)->write(&m), true);
  }
  wns::msg::StepEvent m = wns::dds::to_msg("plain-0", 2000, s);
  ASSERT_EQ(unsharded.for_device("plain-0")->write(&m), true);  // transient local: readers get it on match

  std::set<std::string> got_shard, got_plain, got_every;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until && got_every.size() < ids.size() + 1) {
    take(every, got_every);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the other readers had as long, and then some
  take(shard, got_shard);
  take(plain, got_plain);
  take(every, got_every);
  EXPECT_EQ(got_every.size(), ids.size() + 1);
  EXPECT_EQ(got_shard, of_k0);
  EXPECT_EQ(got_plain, std::set<std::string>{"plain-0"});
  EXPECT_GE(sharded.matched_readers(), 2);  // the shard reader (on k0's writer) and the every-partition reader
}

// Before a gateway leaves it waits for its readers' acknowledgments
// (gateway::flush_before_leaving): once the wait returns true, every sample
// written is in the matched reader already, so none is lost with the process.
TEST(DdsShards, AcknowledgedMeansEverySampleWrittenIsInTheMatchedReader) {
  std::vector<std::string> ids;
  for (int i = 0; i < 40; ++i) ids.push_back("acked-" + std::to_string(i));
  wns::dds::Participant subscriber(options(228));
  fdds::DataReader* every = subscriber.reader(kTopic, wns::dds::step_type(), "event_reader");
  wns::dds::Participant publisher(options(228));
  wns::dds::WearerWriters sharded(publisher, kTopic, wns::dds::step_type(), "event_writer", kShards, ids);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until && sharded.matched_readers() < static_cast<int>(kShards)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(sharded.matched_readers(), static_cast<int>(kShards));
  wns::nav::StepEvent s;
  s.t_s = 1.0;
  std::set<std::string> want;
  for (int step = 0; step < 5; ++step) {
    s.index = step + 1;
    for (const std::string& id : ids) {
      wns::msg::StepEvent m = wns::dds::to_msg(id, 2000, s);
      ASSERT_EQ(sharded.for_device(id)->write(&m), true);
      want.insert(id + "#" + std::to_string(step + 1));
    }
  }
  std::string unacknowledged;
  ASSERT_TRUE(sharded.wait_for_acknowledgments(20.0, &unacknowledged)) << unacknowledged;
  EXPECT_EQ(unacknowledged, "");
  std::set<std::string> got;
  wns::msg::StepEvent m;
  fdds::SampleInfo info;
  while (every->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) got.insert(m.device_id().to_string() + "#" + std::to_string(m.index()));
  }
  EXPECT_EQ(got, want);
}

// take_batches over real DDS (loopback profile, a domain of its own): every
// sample the reader holds is handed over once, in order per wearer, in
// batches of the reader's max_samples_per_read, and `more` stops it.
#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/dds/take.hpp"

#include "wnsPubSubTypes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <string>
#include <thread>

namespace fdds = eprosima::fastdds::dds;

TEST(DdsTake, EverySampleHeldIsHandedOverOnceInOrderPerWearer) {
  wns::dds::DdsOptions o;
  o.profile_files = {WNS_QOS_FILE, WNS_LOOPBACK_FILE};
  o.domain_id = 229;  // apart from the other tests' participants
  wns::dds::Participant subscriber(o);
  fdds::DataReader* reader = subscriber.reader("test_take_steps", wns::dds::step_type(), "event_reader");
  ASSERT_EQ(reader->get_qos().reader_resource_limits().max_samples_per_read, 32);  // Fast DDS's default
  wns::dds::Participant publisher(o);
  fdds::DataWriter* writer = publisher.writer("test_take_steps", wns::dds::step_type(), "event_writer");
  constexpr int kWearers = 10;
  constexpr int kSteps = 10;  // 100 samples: batches of 32, 32, 32 and 4
  wns::nav::StepEvent s;
  for (int k = 1; k <= kSteps; ++k) {
    s.index = static_cast<std::uint64_t>(k);
    for (int w = 0; w < kWearers; ++w) {
      wns::msg::StepEvent m = wns::dds::to_msg("wearer-" + std::to_string(w), 2000, s);
      ASSERT_TRUE(writer->write(&m));  // transient local: the reader gets them on match
    }
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until && reader->get_unread_count() < kWearers * kSteps) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(reader->get_unread_count(), static_cast<std::uint64_t>(kWearers * kSteps));

  int asked = 0;
  EXPECT_EQ(wns::dds::take_batches<wns::msg::StepEvent>(
                *reader, [](const wns::msg::StepEvent&, const fdds::SampleInfo&) { FAIL(); },
                [&asked] { return ++asked > 1; }),
            0u);  // `more` said no before the first take
  std::map<std::string, std::uint64_t> last;
  int handed = 0;
  bool in_order = true;
  const std::size_t taken = wns::dds::take_batches<wns::msg::StepEvent>(
      *reader, [&](const wns::msg::StepEvent& m, const fdds::SampleInfo& info) {
        EXPECT_TRUE(info.valid_data);
        std::uint64_t& before = last[m.device_id().to_string()];
        in_order = in_order && m.index() == before + 1;
        before = m.index();
        ++handed;
      });
  EXPECT_EQ(taken, static_cast<std::size_t>(kWearers * kSteps));
  EXPECT_EQ(handed, kWearers * kSteps);
  EXPECT_TRUE(in_order);
  EXPECT_EQ(last.size(), static_cast<std::size_t>(kWearers));
  EXPECT_EQ(reader->get_unread_count(), 0u);
}

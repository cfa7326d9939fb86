// The recorder's queue between the readers' threads and the writing thread:
// bounded, in order, every sample handed over once, drops counted per topic.
#include "take_queue.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <thread>
#include <vector>

namespace wns::record {
namespace {

Taken sample(std::size_t topic, std::uint64_t n) { return Taken{topic, n, n, {static_cast<std::uint8_t>(n)}}; }

TEST(TakeQueue, HoldsUpToItsCapacityInOrderAndCountsWhatItRefused) {
  TakeQueue q(3, 2);
  for (std::uint64_t n = 0; n < 3; ++n) {
    Taken t = sample(n % 2, n);
    EXPECT_TRUE(q.push(t));
  }
  EXPECT_TRUE(q.full());
  Taken refused = sample(1, 9);
  EXPECT_FALSE(q.push(refused));
  EXPECT_EQ(refused.bytes.size(), 1U) << "a refused sample is left to its reader untouched";
  q.count_dropped(1);
  std::vector<Taken> out;
  EXPECT_EQ(q.take_all(out), 3U);
  ASSERT_EQ(out.size(), 3U);
  for (std::uint64_t n = 0; n < 3; ++n) EXPECT_EQ(out[n].log_time_ns, n);
  const TakeQueue::Counters c = q.counters();
  EXPECT_EQ(c.depth, 0U);
  EXPECT_EQ(c.peak_depth, 3U);
  EXPECT_EQ(c.capacity, 3U);
  EXPECT_EQ(c.dropped, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(c.dropped_total, 1U);
  EXPECT_FALSE(q.full());
}

TEST(TakeQueue, AReliableSampleAlreadyTakenGoesPastTheCapacity) {
  TakeQueue q(1, 1);
  Taken a = sample(0, 1);
  Taken b = sample(0, 2);
  ASSERT_TRUE(q.push(a));
  q.push_past_capacity(b);
  std::vector<Taken> out{sample(0, 0)};
  EXPECT_EQ(q.take_all(out), 2U);
  ASSERT_EQ(out.size(), 3U) << "take_all appends";
  EXPECT_EQ(out[2].log_time_ns, 2U);
  EXPECT_EQ(q.counters().peak_depth, 2U);
}

TEST(TakeQueue, EverySampleFromTwoReaderThreadsIsHandedOverOnce) {
  constexpr std::uint64_t kPerThread = 20000;
  TakeQueue q(256, 2);
  std::vector<std::thread> readers;
  for (std::size_t topic = 0; topic < 2; ++topic) {
    readers.emplace_back([&q, topic] {
      for (std::uint64_t n = 0; n < kPerThread; ++n) {
        Taken t = sample(topic, topic * kPerThread + n);
        while (!q.push(t)) std::this_thread::yield();  // as a reliable reader waits for room
      }
    });
  }
  std::set<std::uint64_t> seen;
  std::vector<Taken> out;
  while (seen.size() < 2 * kPerThread) {
    out.clear();
    q.take_all(out);
    for (const Taken& t : out) EXPECT_TRUE(seen.insert(t.log_time_ns).second) << "twice: " << t.log_time_ns;
    EXPECT_LE(q.counters().peak_depth, 256U);
  }
  for (std::thread& t : readers) t.join();
  EXPECT_EQ(q.counters().dropped_total, 0U);
}

}  // namespace
}  // namespace wns::record

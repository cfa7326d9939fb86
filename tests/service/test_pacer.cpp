// The pacer's tick: run on the waiting thread while it waits (the watchdog
// ping of the gateways), and never once the wait is over or stopped.
#include "wns/service/pacer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace {

using wns::service::Pacer;
using namespace std::chrono_literals;

TEST(PacerTick, RunsAtLeastOncePerPeriodWhileWaiting) {
  Pacer pacer(Pacer::now_unix_s(), 0.0, 1.0);
  int ticks = 0;
  const std::thread::id waiter = std::this_thread::get_id();
  bool same_thread = true;
  pacer.set_tick(
      [&] {
        ++ticks;
        same_thread = same_thread && std::this_thread::get_id() == waiter;
      },
      50ms);
  EXPECT_TRUE(pacer.wait_until(0.4));
  // 0.4 s of waiting with a 50 ms tick: 7 or 8 ticks on an idle machine (at least 3 on a loaded one).
  EXPECT_GE(ticks, 3);
  EXPECT_LE(ticks, 9);
  EXPECT_TRUE(same_thread);
}

TEST(PacerTick, SleepForTicksAndEndsEarlyOnStop) {
  Pacer pacer(Pacer::now_unix_s(), 0.0, 1.0);
  std::atomic<int> ticks{0};
  pacer.set_tick([&] { ++ticks; }, 20ms);
  std::thread stopper([&] {
    std::this_thread::sleep_for(200ms);
    pacer.stop();
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(pacer.sleep_for(30.0));
  const auto waited = std::chrono::steady_clock::now() - t0;
  stopper.join();
  EXPECT_LT(waited, 5s);
  EXPECT_GE(ticks.load(), 2);
  const int after_stop = ticks.load();
  EXPECT_FALSE(pacer.wait_until(100.0));
  EXPECT_EQ(ticks.load(), after_stop);
}

TEST(PacerTick, AWaitWithoutTickStillEndsAtItsTime) {
  Pacer pacer(Pacer::now_unix_s(), 10.0, 2.0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(pacer.wait_until(10.4));  // 0.2 s of wall time at rate 2
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(waited, 150ms);
  EXPECT_LT(waited, 2s);
}

}  // namespace

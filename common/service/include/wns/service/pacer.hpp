// Replays data time at wall-clock pace: data time t maps to the wall time
// start_unix_s + (t - t0) / rate. Waits end early on stop(). A tick set with
// set_tick runs on the waiting thread at least once per tick period while it
// waits (the service's watchdog ping, which so stops when the pacing thread stalls).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>

namespace wns::service {

class Pacer {
 public:
  /// rate <= 0 means as fast as possible.
  Pacer(double start_unix_s, double t0_data_s, double rate);
  /// Returns false if stopped before the time came.
  bool wait_until(double t_data_s);
  void stop();
  bool stopped() const;
  static double now_unix_s();
  /// Called by wait_until and sleep_for, on the waiting thread, at least every period while waiting.
  void set_tick(std::function<void()> tick, std::chrono::steady_clock::duration period);
  /// Waits wall_s seconds of wall time; returns false if stopped before.
  bool sleep_for(double wall_s);

 private:
  double start_unix_s_;
  double t0_data_s_;
  double rate_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stopped_ = false;
  std::function<void()> tick_;
  std::chrono::steady_clock::duration tick_period_{0};
  bool wait_deadline(std::unique_lock<std::mutex>& lock, std::chrono::system_clock::time_point deadline);
};

}  // namespace wns::service

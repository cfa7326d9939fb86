// Replays data time at wall-clock pace: data time t maps to the wall time
// start_unix_s + (t - t0) / rate. Waits end early on stop().
#pragma once

#include <condition_variable>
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

 private:
  double start_unix_s_;
  double t0_data_s_;
  double rate_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stopped_ = false;
};

}  // namespace wns::service

#include "wns/service/pacer.hpp"

#include <algorithm>

namespace wns::service {

Pacer::Pacer(double start_unix_s, double t0_data_s, double rate)
    : start_unix_s_(start_unix_s), t0_data_s_(t0_data_s), rate_(rate) {}

double Pacer::now_unix_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

void Pacer::set_tick(std::function<void()> tick, std::chrono::steady_clock::duration period) {
  const std::lock_guard<std::mutex> lock(mutex_);
  tick_ = std::move(tick);
  tick_period_ = period;
}

bool Pacer::wait_deadline(std::unique_lock<std::mutex>& lock, std::chrono::system_clock::time_point deadline) {
  for (;;) {
    if (tick_ && tick_period_.count() > 0) {
      // Wake at least once per tick period to run the tick, without the lock held.
      const auto wake =
          std::min(deadline, std::chrono::system_clock::now() +
                                 std::chrono::duration_cast<std::chrono::system_clock::duration>(tick_period_));
      cv_.wait_until(lock, wake, [this] { return stopped_; });
      if (stopped_) return false;
      if (std::chrono::system_clock::now() >= deadline) return true;
      const std::function<void()> tick = tick_;
      lock.unlock();
      tick();
      lock.lock();
    } else {
      cv_.wait_until(lock, deadline, [this] { return stopped_; });
      return !stopped_;
    }
  }
}

bool Pacer::wait_until(double t_data_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (rate_ <= 0.0) return !stopped_;
  const double wall = start_unix_s_ + (t_data_s - t0_data_s_) / rate_;
  const auto deadline = std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(wall)));
  return wait_deadline(lock, deadline);
}

bool Pacer::sleep_for(double wall_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto deadline = std::chrono::system_clock::now() +
                        std::chrono::duration_cast<std::chrono::system_clock::duration>(
                            std::chrono::duration<double>(std::max(wall_s, 0.0)));
  return wait_deadline(lock, deadline);
}

void Pacer::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  cv_.notify_all();
}

bool Pacer::stopped() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return stopped_;
}

}  // namespace wns::service

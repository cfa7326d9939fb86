#include "wns/service/pacer.hpp"

#include <chrono>

namespace wns::service {

Pacer::Pacer(double start_unix_s, double t0_data_s, double rate)
    : start_unix_s_(start_unix_s), t0_data_s_(t0_data_s), rate_(rate) {}

double Pacer::now_unix_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool Pacer::wait_until(double t_data_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (rate_ <= 0.0) return !stopped_;
  const double wall = start_unix_s_ + (t_data_s - t0_data_s_) / rate_;
  const auto deadline = std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(wall)));
  cv_.wait_until(lock, deadline, [this] { return stopped_; });
  return !stopped_;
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

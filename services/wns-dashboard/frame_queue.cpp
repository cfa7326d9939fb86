#include "frame_queue.hpp"

#include <algorithm>
#include <utility>

namespace wns::dashboard {

FrameQueue::FrameQueue(std::size_t max_data_frames) : max_data_frames_(std::max<std::size_t>(max_data_frames, 1)) {}

void FrameQueue::push_control(std::string text) { control_.push_back(std::move(text)); }

bool FrameQueue::push_data(std::uint32_t subscription_id, std::string bytes) {
  bool dropped = false;
  if (data_.size() >= max_data_frames_) {
    data_.pop_front();
    ++dropped_;
    dropped = true;
  }
  data_.push_back(OutFrame{true, subscription_id, std::move(bytes)});
  return dropped;
}

std::optional<OutFrame> FrameQueue::pop() {
  if (!control_.empty()) {
    OutFrame f{false, 0, std::move(control_.front())};
    control_.pop_front();
    return f;
  }
  if (!data_.empty()) {
    OutFrame f = std::move(data_.front());
    data_.pop_front();
    return f;
  }
  return std::nullopt;
}

std::size_t FrameQueue::remove_subscription(std::uint32_t subscription_id) {
  const std::size_t before = data_.size();
  data_.erase(std::remove_if(data_.begin(), data_.end(),
                             [&](const OutFrame& f) { return f.subscription_id == subscription_id; }),
              data_.end());
  return before - data_.size();
}

}  // namespace wns::dashboard

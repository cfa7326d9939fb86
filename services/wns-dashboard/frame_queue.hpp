// One client's outgoing WebSocket messages: control texts (serverInfo,
// advertise, status) are never dropped; data frames are bounded, and a full
// queue drops its oldest data frame and counts it, so a slow client never
// holds up the DDS side. Not thread-safe: the owner locks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace wns::dashboard {

struct OutFrame {
  bool binary = false;
  std::uint32_t subscription_id = 0;  ///< data frames only
  std::string bytes;
};

class FrameQueue {
 public:
  /// max_data_frames >= 1.
  explicit FrameQueue(std::size_t max_data_frames);

  void push_control(std::string text);
  /// Returns true when an older data frame was dropped to make room.
  bool push_data(std::uint32_t subscription_id, std::string bytes);
  /// Control texts first, then data frames, each in arrival order.
  std::optional<OutFrame> pop();
  /// Drops the queued data frames of a subscription (after an unsubscribe); returns how many.
  std::size_t remove_subscription(std::uint32_t subscription_id);

  std::size_t size() const { return control_.size() + data_.size(); }
  std::uint64_t dropped() const { return dropped_; }

 private:
  std::size_t max_data_frames_;
  std::deque<std::string> control_;
  std::deque<OutFrame> data_;
  std::uint64_t dropped_ = 0;
};

}  // namespace wns::dashboard

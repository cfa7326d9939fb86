#include "take_queue.hpp"

#include <algorithm>
#include <iterator>
#include <numeric>
#include <utility>

namespace wns::record {

TakeQueue::TakeQueue(std::size_t capacity, std::size_t topics) : capacity_(capacity), dropped_(topics, 0) {
  items_.reserve(std::min<std::size_t>(capacity, 4096));
}

bool TakeQueue::push(Taken& sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (items_.size() >= capacity_) return false;
  items_.push_back(std::move(sample));
  peak_depth_ = std::max(peak_depth_, items_.size());
  return true;
}

void TakeQueue::push_past_capacity(Taken& sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  items_.push_back(std::move(sample));
  peak_depth_ = std::max(peak_depth_, items_.size());
}

bool TakeQueue::full() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return items_.size() >= capacity_;
}

std::size_t TakeQueue::take_all(std::vector<Taken>& out) {
  std::vector<Taken> taken;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    taken.swap(items_);
    items_.reserve(std::min<std::size_t>(capacity_, std::max<std::size_t>(taken.size(), 64)));
  }
  const std::size_t n = taken.size();
  if (out.empty()) {
    out.swap(taken);
  } else {
    out.insert(out.end(), std::make_move_iterator(taken.begin()), std::make_move_iterator(taken.end()));
  }
  return n;
}

void TakeQueue::count_dropped(std::size_t topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++dropped_.at(topic);
}

TakeQueue::Counters TakeQueue::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Counters c;
  c.depth = items_.size();
  c.peak_depth = peak_depth_;
  c.capacity = capacity_;
  c.dropped = dropped_;
  c.dropped_total = std::accumulate(dropped_.begin(), dropped_.end(), std::uint64_t{0});
  return c;
}

}  // namespace wns::record

// The hand-over between the readers, which take samples on Fast DDS's own
// threads as they arrive, and the thread that sorts, writes and compresses
// them: a bounded queue. A sample that finds it full is not queued; the
// reader counts it as dropped (a best-effort topic) or leaves it in the DDS
// reader, whose full history then holds the writer back (a reliable topic).
#pragma once

#include "session.hpp"

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

namespace wns::record {

class TakeQueue {
 public:
  /// capacity: samples queued at the most; topics: how many topics count drops.
  TakeQueue(std::size_t capacity, std::size_t topics);

  /// Queues the sample; false, leaving it untouched, when the queue is full.
  bool push(Taken& sample);
  /// Queues the sample whatever the depth: a reliable sample already taken
  /// from its reader when the queue filled meanwhile (by at most one per
  /// reader thread).
  void push_past_capacity(Taken& sample);
  bool full() const;
  /// Appends every queued sample to out, in the order queued; returns how many.
  std::size_t take_all(std::vector<Taken>& out);

  /// A sample of the topic that found the queue full and was not kept.
  void count_dropped(std::size_t topic);

  struct Counters {
    std::size_t depth = 0;       ///< samples queued now
    std::size_t peak_depth = 0;  ///< the most queued at once since the start
    std::size_t capacity = 0;
    std::vector<std::uint64_t> dropped;  ///< per topic, samples not kept because the queue was full
    std::uint64_t dropped_total = 0;
  };
  Counters counters() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Taken> items_;
  std::size_t capacity_;
  std::size_t peak_depth_ = 0;
  std::vector<std::uint64_t> dropped_;
};

}  // namespace wns::record

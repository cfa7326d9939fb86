// A topic's reader emptied into the recorder's queue: on Fast DDS's thread as
// samples arrive (on_data_available), and by the writing thread on every
// pass for what a full queue left behind. A best-effort sample that finds
// the queue full is dropped and counted; a reliable one stays in the reader,
// whose history (KEEP_ALL, bounded per wearer) then refuses more, so that the reliable
// writer holds back and sends again instead of the recorder losing it.
#pragma once

#include "take_queue.hpp"

#include "wns/dds/raw_topics.hpp"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

namespace wns::record {

/// The recorder's reader QoS: the topic's own profile with a deeper history,
/// KEEP_LAST best_effort_depth per wearer for a best-effort topic, KEEP_ALL
/// up to reliable_samples per wearer for a reliable one.
eprosima::fastdds::dds::DataReaderQos recorder_reader_qos(eprosima::fastdds::dds::DataReaderQos qos,
                                                          int best_effort_depth, int reliable_samples);

class ReaderDrain : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderDrain(std::size_t topic_index, std::string topic, bool reliable, TakeQueue& queue);

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override { drain(*reader); }
  /// Says on the log when a writer of the topic is matched or goes ("wns_gnss_epoch: 1 writer(s) matched").
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;
  /// Takes what the reader holds into the queue (a reliable topic: until the queue is full).
  void drain(eprosima::fastdds::dds::DataReader& reader);

  bool reliable() const { return reliable_; }
  /// Samples too short for an encapsulation header, said on the log and not recorded.
  std::uint64_t rejected() const { return rejected_.load(); }

 private:
  std::size_t topic_index_;
  std::string topic_;
  bool reliable_;
  TakeQueue& queue_;
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace wns::record

// A topic's reader emptied into the recorder's queue by the drain thread
// (DrainThread), every drain period, in batches; the writing thread takes the
// queue, writes and compresses. A best-effort sample that finds the queue
// full is dropped and counted; a reliable one stays in the reader, whose
// history (KEEP_ALL, bounded per wearer) then refuses more, so that the
// reliable writer holds back and sends again instead of the recorder losing it.
//
// Not from on_data_available: Fast DDS 2.9 walks a reader's instances and its
// reliable samples still waiting for a repair on every take, so a take per
// arriving sample costs the wearers times the samples. Measured at 300 wearers
// at ten times their live rate: taking on each arrival, the recorder used a
// whole core and lost 31,000 to 131,000 of 900,000 samples, reliable ones
// among them; from a drain thread, 0.9 of a core and 147 to 939 IMU batches
// (docs/benchmarks.md, "Recording throughput").
#pragma once

#include "take_queue.hpp"

#include "wns/dds/raw_topics.hpp"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace wns::record {

/// The recorder's reader QoS: the topic's own profile with a deeper history,
/// KEEP_LAST best_effort_depth per wearer for a best-effort topic, KEEP_ALL
/// up to reliable_samples per wearer for a reliable one.
eprosima::fastdds::dds::DataReaderQos recorder_reader_qos(eprosima::fastdds::dds::DataReaderQos qos,
                                                          int best_effort_depth, int reliable_samples);

class ReaderDrain : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderDrain(std::size_t topic_index, std::string topic, bool reliable, TakeQueue& queue);

  /// Says on the log when a writer of the topic is matched or goes ("wns_gnss_epoch: 1 writer(s) matched").
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;
  /// Counts the samples DDS saw go missing before they reached the reader (a best-effort
  /// sample lost on the way, or overwritten in a KEEP_LAST history before it was taken).
  void on_sample_lost(eprosima::fastdds::dds::DataReader* reader,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override;
  /// Takes what the reader holds into the queue (a reliable topic: until the queue is full).
  void drain(eprosima::fastdds::dds::DataReader& reader);

  /// Samples too short for an encapsulation header, said on the log and not recorded.
  std::uint64_t rejected() const { return rejected_.load(); }
  /// Samples reported lost by DDS (on_sample_lost).
  std::uint64_t lost() const { return lost_.load(); }

 private:
  /// One taken sample into the queue (a best-effort one dropped and counted when it is full); its
  /// bytes are moved out of the loaned sample, which the next deserialization fills anew.
  void keep(dds::RawSample& sample, const eprosima::fastdds::dds::SampleInfo& info);

  std::size_t topic_index_;
  std::string topic_;
  bool reliable_;
  TakeQueue& queue_;
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::uint64_t> lost_{0};
};

/// The thread that drains every reader into the queue once per period, from
/// its start until stop() (or its destruction).
class DrainThread {
 public:
  DrainThread(std::vector<ReaderDrain*> drains, std::vector<eprosima::fastdds::dds::DataReader*> readers,
              double period_s);
  ~DrainThread() { stop(); }
  DrainThread(const DrainThread&) = delete;
  DrainThread& operator=(const DrainThread&) = delete;
  /// Joins the thread; the readers are not drained again after it returns.
  void stop();
  /// Every reader drained once, on the calling thread.
  void drain_all();

 private:
  void run();

  std::vector<ReaderDrain*> drains_;
  std::vector<eprosima::fastdds::dds::DataReader*> readers_;
  double period_s_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace wns::record

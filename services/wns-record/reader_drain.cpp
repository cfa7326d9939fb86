#include "reader_drain.hpp"

#include "wns/service/log.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <utility>

namespace wns::record {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

fdds::DataReaderQos recorder_reader_qos(fdds::DataReaderQos qos, int best_effort_depth, int reliable_samples) {
  if (qos.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS) {
    qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = 0;  // per wearer only: Fast DDS wants no total with no instance limit
    qos.resource_limits().max_instances = 0;
    qos.resource_limits().max_samples_per_instance = reliable_samples;
  } else {
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = best_effort_depth;
    qos.resource_limits().max_samples_per_instance = best_effort_depth;
  }
  return qos;
}

ReaderDrain::ReaderDrain(std::size_t topic_index, std::string topic, bool reliable, TakeQueue& queue)
    : topic_index_(topic_index), topic_(std::move(topic)), reliable_(reliable), queue_(queue) {}

void ReaderDrain::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) {
  service::log_info(topic_ + ": " + std::to_string(status.current_count) + " writer(s) matched");
}

void ReaderDrain::drain(fdds::DataReader& reader) {
  dds::RawSample sample;
  fdds::SampleInfo info;
  while (!(reliable_ && queue_.full()) && reader.take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (sample.bytes.size() < 4) {
      ++rejected_;
      service::log_warn("a " + topic_ + " sample of " + std::to_string(sample.bytes.size()) +
                        " bytes has no encapsulation header: not recorded");
      continue;
    }
    const std::int64_t received = info.reception_timestamp.to_ns();
    Taken t{topic_index_, received > 0 ? static_cast<std::uint64_t>(received) : now_ns(),
            static_cast<std::uint64_t>(std::max<std::int64_t>(info.source_timestamp.to_ns(), 0)),
            std::move(sample.bytes)};
    sample.bytes.clear();
    if (queue_.push(t)) continue;
    if (reliable_) {
      queue_.push_past_capacity(t);  // taken already: kept, never dropped
    } else {
      queue_.count_dropped(topic_index_);
    }
  }
}

}  // namespace wns::record

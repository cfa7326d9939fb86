#include "reader_drain.hpp"

#include "wns/dds/take.hpp"
#include "wns/service/log.hpp"

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <chrono>
#include <utility>

namespace wns::record {

namespace fdds = eprosima::fastdds::dds;

namespace {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

fdds::DataReaderQos recorder_reader_qos(fdds::DataReaderQos qos, int best_effort_depth, int reliable_samples) {
  // No deadline: the recorder reports no silent wearer, and Fast DDS 2.9 looks for the
  // next deadline through every instance of the reader on each sample received.
  qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
  // Taken in batches of up to 256 (Fast DDS's default is 32): one walk of the instances per batch.
  qos.reader_resource_limits().max_samples_per_read = 256;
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

void ReaderDrain::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) {
  if (status.total_count_change > 0) lost_ += static_cast<std::uint64_t>(status.total_count_change);
}

void ReaderDrain::drain(fdds::DataReader& reader) {
  dds::take_batches<dds::RawSample>(
      reader, [this](dds::RawSample& sample, const fdds::SampleInfo& info) { keep(sample, info); },
      [this] { return !(reliable_ && queue_.full()); });
}

void ReaderDrain::keep(dds::RawSample& sample, const fdds::SampleInfo& info) {
  if (sample.bytes.size() < 4) {
    ++rejected_;
    service::log_warn("a " + topic_ + " sample of " + std::to_string(sample.bytes.size()) +
                      " bytes has no encapsulation header: not recorded");
    return;
  }
  const std::int64_t received = info.reception_timestamp.to_ns();
  Taken t{topic_index_, received > 0 ? static_cast<std::uint64_t>(received) : now_ns(),
          static_cast<std::uint64_t>(std::max<std::int64_t>(info.source_timestamp.to_ns(), 0)),
          std::move(sample.bytes)};
  if (queue_.push(t)) return;
  if (reliable_) {
    queue_.push_past_capacity(t);  // taken already: kept, never dropped
  } else {
    queue_.count_dropped(topic_index_);
  }
}

DrainThread::DrainThread(std::vector<ReaderDrain*> drains, std::vector<fdds::DataReader*> readers, double period_s)
    : drains_(std::move(drains)), readers_(std::move(readers)), period_s_(period_s), thread_([this] { run(); }) {}

void DrainThread::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void DrainThread::drain_all() {
  for (std::size_t i = 0; i < drains_.size(); ++i) drains_[i]->drain(*readers_[i]);
}

void DrainThread::run() {
  const auto period =
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_s_));
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    drain_all();
    lock.lock();
    wake_.wait_for(lock, period, [this] { return stopping_; });
  }
}

}  // namespace wns::record

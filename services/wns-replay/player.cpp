#include "player.hpp"

#include "wns/service/log.hpp"

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace wns::replay {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

struct Player::Impl {
  const Recording& recording;
  dds::RawParticipant participant;
  std::map<const dds::TopicInfo*, fdds::DataWriter*> writers;
  std::mutex mutex;
  std::unique_ptr<service::Pacer> pacer;
  std::atomic<bool> stopped{false};

  Impl(const wns::dds::DdsOptions& dds, const Recording& r) : recording(r), participant(dds) {
    for (const Entry& e : r.entries) {
      if (writers.count(e.topic) == 0) writers[e.topic] = participant.writer(*e.topic);
    }
  }

  bool sleep_s(double s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
    while (!stopped && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return !stopped;
  }

  void wait_for_readers(const PlayOptions& o) {
    if (o.wait_for_readers_s <= 0.0) return;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_for_readers_s);
    for (const auto& [topic, w] : writers) {
      fdds::PublicationMatchedStatus st;
      while (!stopped && std::chrono::steady_clock::now() < until) {
        w->get_publication_matched_status(st);
        if (st.current_count > 0) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      if (st.current_count == 0) service::log_warn("no reader of " + topic->topic + " yet: publishing anyway");
    }
    sleep_s(o.settle_s);
  }
};

Player::Player(const wns::dds::DdsOptions& dds, const Recording& recording) : impl_(new Impl(dds, recording)) {}

Player::~Player() { delete impl_; }

void Player::stop() {
  impl_->stopped = true;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->pacer) impl_->pacer->stop();
}

PlayReport Player::play(const PlayOptions& o) {
  Impl& m = *impl_;
  PlayReport report;
  m.wait_for_readers(o);
  const auto& entries = m.recording.entries;
  if (entries.empty()) return report;
  const double t0_s = static_cast<double>(entries.front().log_time_ns) * 1e-9;
  dds::RawSample sample;
  do {
    {
      std::lock_guard<std::mutex> lock(m.mutex);
      if (m.stopped) break;
      m.pacer = std::make_unique<service::Pacer>(service::Pacer::now_unix_s(), t0_s, o.rate);
    }
    for (const Entry& e : entries) {
      if (!m.pacer->wait_until(static_cast<double>(e.log_time_ns) * 1e-9)) break;
      sample.bytes = e.bytes;
      if (m.writers.at(e.topic)->write(&sample)) {
        ++report.published;
      } else {
        ++report.failed;
      }
    }
    ++report.loops;
  } while (o.loop && !m.stopped);
  // Reliable topics: let the readers have everything before the writers go.
  for (const auto& [topic, w] : m.writers) w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0));
  m.sleep_s(0.2);
  return report;
}

}  // namespace wns::replay

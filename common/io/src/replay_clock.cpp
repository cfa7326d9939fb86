#include "wns/io/replay_clock.hpp"

#include <boost/asio/post.hpp>

namespace wns::io {

SteadyReplayClock::SteadyReplayClock(boost::asio::io_context& io) : timer_(io) {}

ReplayClock::Duration SteadyReplayClock::now() const {
  return std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now().time_since_epoch());
}

void SteadyReplayClock::wait_until(Duration deadline, WaitHandler done) {
  timer_.expires_at(
      std::chrono::steady_clock::time_point(std::chrono::duration_cast<std::chrono::steady_clock::duration>(deadline)));
  timer_.async_wait([done = std::move(done)](const boost::system::error_code& ec) { done(!ec); });
}

void SteadyReplayClock::cancel() { timer_.cancel(); }

FakeReplayClock::FakeReplayClock(boost::asio::io_context& io, Duration start) : io_(io), now_(start) {}

void FakeReplayClock::wait_until(Duration deadline, WaitHandler done) {
  if (done_) complete(false);
  deadline_ = deadline;
  done_ = std::move(done);
  if (now_ >= deadline_) complete(true);
}

void FakeReplayClock::cancel() {
  if (done_) complete(false);
}

void FakeReplayClock::advance(Duration step) {
  now_ += step;
  if (done_ && now_ >= deadline_) complete(true);
}

void FakeReplayClock::complete(bool reached) {
  WaitHandler done = std::move(done_);
  done_ = nullptr;
  boost::asio::post(io_, [done = std::move(done), reached] { done(reached); });
}

}  // namespace wns::io

// The clock that paces a replay, as an interface so tests run on fake time.
// Times are durations since the clock's own epoch. One wait at a time.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <functional>

namespace wns::io {

class ReplayClock {
 public:
  using Duration = std::chrono::nanoseconds;
  /// Called on the io_context: true once now() >= deadline, false if cancelled.
  using WaitHandler = std::function<void(bool reached)>;

  virtual ~ReplayClock() = default;
  virtual Duration now() const = 0;
  /// Replaces any wait in progress (which then completes with false).
  virtual void wait_until(Duration deadline, WaitHandler done) = 0;
  virtual void cancel() = 0;
};

/// std::chrono::steady_clock through a boost::asio::steady_timer.
class SteadyReplayClock final : public ReplayClock {
 public:
  explicit SteadyReplayClock(boost::asio::io_context& io);
  Duration now() const override;
  void wait_until(Duration deadline, WaitHandler done) override;
  void cancel() override;

 private:
  boost::asio::steady_timer timer_;
};

/// Time moves only when advance() is called; due waits complete through the
/// io_context (run or poll it afterwards).
class FakeReplayClock final : public ReplayClock {
 public:
  explicit FakeReplayClock(boost::asio::io_context& io, Duration start = Duration::zero());
  Duration now() const override { return now_; }
  void wait_until(Duration deadline, WaitHandler done) override;
  void cancel() override;
  void advance(Duration step);
  bool waiting() const { return static_cast<bool>(done_); }
  Duration deadline() const { return deadline_; }

 private:
  void complete(bool reached);

  boost::asio::io_context& io_;
  Duration now_;
  Duration deadline_ = Duration::zero();
  WaitHandler done_;
};

}  // namespace wns::io

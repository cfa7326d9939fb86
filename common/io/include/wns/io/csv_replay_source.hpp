// IMU frames replayed from a log file (wns_pdr's readers: navigine, oxford,
// longmont-imu, generic) in batches of batch_size samples. At recorded pace
// a batch is delivered when the time of its last sample, counted from the
// file's first sample and divided by rate_multiplier, has elapsed on the
// replay clock since start(); fast pace delivers one batch per io_context
// turn. Lines that do not parse, non-finite values and samples that go back
// in time are rejected and counted when the file is read at start().
// Formats with absolute times (longmont-imu) give each frame its GPS week,
// a frame never spanning two.
// on_end is called after the last batch.
#pragma once

#include "wns/io/imu_source.hpp"
#include "wns/io/options.hpp"
#include "wns/io/replay_clock.hpp"

#include <boost/asio/io_context.hpp>

#include <memory>
#include <vector>

namespace wns::io {

class CsvReplaySource final : public ImuSource {
 public:
  /// options must pass validate(). clock: nullptr for the steady clock, or
  /// one (e.g. a FakeReplayClock) that outlives this source.
  CsvReplaySource(boost::asio::io_context& io, CsvReplayOptions options, Handlers handlers,
                  ReplayClock* clock = nullptr);
  ~CsvReplaySource() override;

  /// Reads the whole file; throws std::runtime_error if it cannot be opened.
  void start() override;
  void stop() override;
  SourceCounters counters() const override { return outlet_.counters(); }
  bool finished() const { return next_ >= batches_.size() && started_; }
  std::size_t batches_total() const { return batches_.size(); }

 private:
  void load();
  void schedule();
  void deliver();
  /// When batch number `batch` falls due on the replay clock.
  ReplayClock::Duration due(std::size_t batch) const;

  boost::asio::io_context& io_;
  CsvReplayOptions options_;
  std::string place_;
  Outlet outlet_;
  std::unique_ptr<ReplayClock> own_clock_;
  ReplayClock* clock_;
  std::vector<ImuFrame> batches_;
  std::vector<double> batch_last_s_;  ///< time of each batch's last sample, continuous across weeks
  std::size_t next_ = 0;
  double first_s_ = 0.0;  ///< of the first sample, continuous across weeks
  ReplayClock::Duration start_ = ReplayClock::Duration::zero();
  bool running_ = false;
  bool started_ = false;
  Liveness liveness_;
};

}  // namespace wns::io

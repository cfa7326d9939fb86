#include "wns/io/csv_replay_source.hpp"

#include "wns/io/csv_batcher.hpp"

#include <boost/asio/post.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wns::io {

CsvReplaySource::CsvReplaySource(boost::asio::io_context& io, CsvReplayOptions options, Handlers handlers,
                                 ReplayClock* clock)
    : io_(io), options_(std::move(options)), place_("csv " + options_.path), outlet_(std::move(handlers)) {
  if (clock == nullptr) own_clock_ = std::make_unique<SteadyReplayClock>(io_);
  clock_ = clock != nullptr ? clock : own_clock_.get();
}

CsvReplaySource::~CsvReplaySource() { stop(); }

void CsvReplaySource::start() {
  if (running_ || started_) return;
  load();
  started_ = true;
  running_ = true;
  start_ = clock_->now();
  schedule();
}

void CsvReplaySource::stop() {
  if (!running_) return;
  running_ = false;
  clock_->cancel();
}

void CsvReplaySource::load() {
  std::ifstream in(options_.path, std::ios::binary);
  if (!in) throw std::runtime_error(place_ + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  outlet_.bytes_received(text.str().size());
  std::istringstream lines(text.str());
  const wns::pdr::io::ImuLog log = wns::pdr::io::read_imu_log(lines, options_.format, options_.time);
  for (const wns::pdr::io::LineIssue& issue : log.issues)
    outlet_.error({ErrorKind::kBadCsvLine, place_ + " line " + std::to_string(issue.line), issue.message});

  CsvBatcher batcher(options_.device_id, options_.time_base, options_.batch_size);
  const CsvBatcher::Sink keep = [this](const ImuFrame& frame, double last_s) {
    batches_.push_back(frame);
    batch_last_s_.push_back(last_s);
  };
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    // Absolute times are ordered across the week: a sample's week counts.
    const int week = log.gps_weeks.empty() ? -1 : log.gps_weeks[i];
    ErrorKind kind = ErrorKind::kBadCsvLine;
    std::string message;
    if (!batcher.add(log.samples[i], week, keep, kind, message))
      outlet_.error({kind, place_ + " line " + std::to_string(log.lines[i]), message});
  }
  batcher.flush(keep);
  first_s_ = batcher.first_s();
}

ReplayClock::Duration CsvReplaySource::due(std::size_t batch) const {
  const double offset_s = (batch_last_s_[batch] - first_s_) / options_.rate_multiplier;
  return start_ + std::chrono::duration_cast<ReplayClock::Duration>(std::chrono::duration<double>(offset_s));
}

void CsvReplaySource::schedule() {
  if (!running_) return;
  if (next_ >= batches_.size()) {
    running_ = false;
    outlet_.end();
    return;
  }
  auto alive = liveness_.token();
  if (options_.pace == ReplayPace::kFast) {
    boost::asio::post(io_, [this, alive] {
      if (!alive.expired() && running_) deliver();
    });
    return;
  }
  clock_->wait_until(due(next_), [this, alive](bool reached) {
    if (!alive.expired() && running_ && reached) deliver();
  });
}

void CsvReplaySource::deliver() {
  outlet_.frame(batches_[next_]);
  ++next_;
  schedule();
}

}  // namespace wns::io

#include "wns/io/csv_replay_source.hpp"

#include "wns/io/sample_check.hpp"
#include "wns/nav/time_constants.hpp"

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

  ImuFrame batch;
  batch.device_id = options_.device_id;
  batch.time_base = options_.time_base;
  const auto close_batch = [&] {
    if (batch.samples.empty()) return;
    batches_.push_back(batch);
    batch_last_s_.push_back(last_s_);
    ++batch.sequence;
    batch.samples.clear();
  };
  bool has_last = false;
  double last_t_s = 0.0;  // as read: time of week for the absolute formats
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const wns::pdr::ImuSample& s = log.samples[i];
    const std::string where = place_ + " line " + std::to_string(log.lines[i]);
    if (!is_finite_sample(s)) {
      outlet_.error({ErrorKind::kNonFinite, where, "non-finite value"});
      continue;
    }
    // Absolute times are ordered across the week: a sample's week counts.
    const int week = log.gps_weeks.empty() ? -1 : log.gps_weeks[i];
    const double t_s = week < 0 ? s.t_s : week * nav::kSecondsPerWeek_s + s.t_s;
    if (has_last && !(t_s > last_s_)) {
      std::ostringstream m;
      m.precision(12);
      m << "t_s " << s.t_s << " not after " << last_t_s;
      outlet_.error({ErrorKind::kTimeOrder, where, m.str()});
      continue;
    }
    if (week != batch.gps_week) close_batch();  // a frame never spans two weeks
    if (!has_last) first_s_ = t_s;
    has_last = true;
    last_s_ = t_s;
    last_t_s = s.t_s;
    batch.gps_week = week;
    batch.samples.push_back(s);
    if (batch.samples.size() == options_.batch_size) close_batch();
  }
  close_batch();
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

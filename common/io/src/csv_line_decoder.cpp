#include "wns/io/csv_line_decoder.hpp"

#include "wns/io/sample_check.hpp"
#include "wns/nav/time_constants.hpp"

#include <sstream>

namespace wns::io {

CsvLineDecoder::CsvLineDecoder(std::string place, CsvLineOptions options, Outlet& outlet)
    : place_(std::move(place)), options_(std::move(options)), outlet_(outlet) {
  batch_.device_id = options_.device_id;
  batch_.time_base = options_.time_base;
}

void CsvLineDecoder::feed(const std::string& bytes) {
  feed(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

void CsvLineDecoder::feed(const std::uint8_t* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      ++line_number_;
      if (overlong_) overlong_ = false;
      else line(partial_);
      partial_.clear();
      continue;
    }
    if (overlong_) {
      outlet_.bytes_discarded(1);
      continue;
    }
    partial_.push_back(c);
    if (partial_.size() > options_.max_line_bytes) {
      reject(line_number_ + 1, ErrorKind::kBadCsvLine,
             "longer than " + std::to_string(options_.max_line_bytes) + " bytes");
      outlet_.bytes_discarded(partial_.size());
      partial_.clear();
      overlong_ = true;
    }
  }
}

void CsvLineDecoder::finish() {
  if (!partial_.empty()) {
    ++line_number_;
    reject(line_number_, ErrorKind::kTruncated,
           "stream ended inside a line of " + std::to_string(partial_.size()) + " bytes");
    outlet_.bytes_discarded(partial_.size());
    partial_.clear();
  }
  overlong_ = false;
  flush();
}

void CsvLineDecoder::reject(std::uint64_t line_number, ErrorKind kind, const std::string& message) {
  outlet_.error({kind, place_ + " line " + std::to_string(line_number), message});
}

void CsvLineDecoder::line(const std::string& text) {
  std::istringstream in(text);
  const wns::pdr::io::ImuLog log = wns::pdr::io::read_imu_log(in, options_.format, options_.time);
  if (!log.issues.empty()) {
    reject(line_number_, ErrorKind::kBadCsvLine, log.issues.front().message);
    return;
  }
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const wns::pdr::ImuSample& s = log.samples[i];
    if (!is_finite_sample(s)) {
      reject(line_number_, ErrorKind::kNonFinite, "non-finite value");
      continue;
    }
    // Absolute times are ordered across the week: a sample's week counts.
    const int week = log.gps_weeks.empty() ? -1 : log.gps_weeks[i];
    const double t_s = week < 0 ? s.t_s : week * nav::kSecondsPerWeek_s + s.t_s;
    if (has_last_ && !(t_s > last_s_)) {
      std::ostringstream m;
      m.precision(12);
      m << "t_s " << s.t_s << " not after " << last_t_s_;
      reject(line_number_, ErrorKind::kTimeOrder, m.str());
      continue;
    }
    if (week != batch_.gps_week) flush();  // a frame never spans two weeks
    has_last_ = true;
    last_s_ = t_s;
    last_t_s_ = s.t_s;
    batch_.gps_week = week;
    batch_.samples.push_back(s);
    if (batch_.samples.size() >= options_.batch_size) flush();
  }
}

void CsvLineDecoder::flush() {
  if (batch_.samples.empty()) return;
  outlet_.frame(batch_);
  ++batch_.sequence;
  batch_.samples.clear();
}

}  // namespace wns::io

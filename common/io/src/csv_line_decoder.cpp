#include "wns/io/csv_line_decoder.hpp"

#include <sstream>

namespace wns::io {

CsvLineDecoder::CsvLineDecoder(std::string place, CsvLineOptions options, Outlet& outlet)
    : place_(std::move(place)),
      options_(std::move(options)),
      outlet_(outlet),
      batcher_(options_.device_id, options_.time_base, options_.batch_size) {}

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
  const CsvBatcher::Sink sink = to_outlet();
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    // Absolute times are ordered across the week: a sample's week counts.
    const int week = log.gps_weeks.empty() ? -1 : log.gps_weeks[i];
    ErrorKind kind = ErrorKind::kBadCsvLine;
    std::string message;
    if (!batcher_.add(log.samples[i], week, sink, kind, message)) reject(line_number_, kind, message);
  }
}

void CsvLineDecoder::flush() { batcher_.flush(to_outlet()); }

CsvBatcher::Sink CsvLineDecoder::to_outlet() {
  return [this](const ImuFrame& frame, double) { outlet_.frame(frame); };
}

}  // namespace wns::io

#include "wns/io/csv_batcher.hpp"

#include "wns/io/sample_check.hpp"
#include "wns/nav/time_constants.hpp"

#include <sstream>

namespace wns::io {

CsvBatcher::CsvBatcher(const std::string& device_id, TimeBase time_base, std::size_t batch_size)
    : batch_size_(batch_size) {
  frame_.device_id = device_id;
  frame_.time_base = time_base;
}

bool CsvBatcher::add(const wns::pdr::ImuSample& s, int week, const Sink& sink, ErrorKind& kind, std::string& message) {
  if (!is_finite_sample(s)) {
    kind = ErrorKind::kNonFinite;
    message = "non-finite value";
    return false;
  }
  const double t_s = week < 0 ? s.t_s : week * nav::kSecondsPerWeek_s + s.t_s;
  if (has_last_ && !(t_s > last_s_)) {
    std::ostringstream m;
    m.precision(12);
    m << "t_s " << s.t_s << " not after " << last_t_s_;
    kind = ErrorKind::kTimeOrder;
    message = m.str();
    return false;
  }
  if (week != frame_.gps_week) flush(sink);  // a frame never spans two weeks
  if (!has_last_) first_s_ = t_s;
  has_last_ = true;
  last_s_ = t_s;
  last_t_s_ = s.t_s;
  frame_.gps_week = week;
  frame_.samples.push_back(s);
  if (frame_.samples.size() >= batch_size_) flush(sink);
  return true;
}

void CsvBatcher::flush(const Sink& sink) {
  if (frame_.samples.empty()) return;
  sink(frame_, last_s_);
  ++frame_.sequence;
  frame_.samples.clear();
}

}  // namespace wns::io

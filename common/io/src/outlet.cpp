#include "wns/io/outlet.hpp"

namespace wns::io {

const char* to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kMalformedLength: return "malformed_length";
    case ErrorKind::kOversize: return "oversize";
    case ErrorKind::kParseFailure: return "parse_failure";
    case ErrorKind::kMissingField: return "missing_field";
    case ErrorKind::kNonFinite: return "non_finite";
    case ErrorKind::kTimeOrder: return "time_order";
    case ErrorKind::kTruncated: return "truncated";
    case ErrorKind::kBadCsvLine: return "bad_csv_line";
    case ErrorKind::kTransport: return "transport";
  }
  return "unknown";
}

std::uint64_t SourceCounters::rejected() const {
  std::uint64_t n = 0;
  for (std::size_t k = 0; k < kErrorKindCount; ++k)
    if (k != static_cast<std::size_t>(ErrorKind::kTransport)) n += errors[k];
  return n;
}

Outlet::Outlet(Handlers handlers) : handlers_(std::move(handlers)) {}

void Outlet::frame(const ImuFrame& frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.frames;
    counters_.samples += frame.samples.size();
  }
  if (handlers_.on_frame) handlers_.on_frame(frame);
}

void Outlet::error(StreamError error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++counters_.errors[static_cast<std::size_t>(error.kind)];
  }
  if (handlers_.on_error) handlers_.on_error(error);
}

void Outlet::end() {
  if (handlers_.on_end) handlers_.on_end();
}

void Outlet::bytes_received(std::size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  counters_.bytes += n;
}

void Outlet::bytes_discarded(std::size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  counters_.bytes_discarded += n;
}

void Outlet::connection_made(bool is_reconnect) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counters_.connections;
  if (is_reconnect) ++counters_.reconnects;
}

SourceCounters Outlet::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

}  // namespace wns::io

// Where decoders and sources hand their results: counts them (thread-safe
// snapshot for status reports) and calls the user's handlers.
#pragma once

#include "wns/io/stream_error.hpp"

#include <mutex>

namespace wns::io {

class Outlet {
 public:
  explicit Outlet(Handlers handlers);

  void frame(const ImuFrame& frame);
  void error(StreamError error);
  void end();
  void bytes_received(std::size_t n);
  void bytes_discarded(std::size_t n);
  void connection_made(bool is_reconnect);

  /// Safe to call from any thread.
  SourceCounters counters() const;

 private:
  Handlers handlers_;
  mutable std::mutex mutex_;
  SourceCounters counters_;
};

}  // namespace wns::io

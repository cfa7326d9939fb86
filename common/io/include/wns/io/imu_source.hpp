// What every input source offers the gateway. Sources live on one
// boost::asio::io_context that the caller runs (one thread); call start()
// and stop() from that thread or while it is not running. Handlers run on
// it too. counters() may be called from any thread.
#pragma once

#include "wns/io/stream_error.hpp"

#include <memory>

namespace wns::io {

class ImuSource {
 public:
  virtual ~ImuSource() = default;
  /// Opens the device, socket or file; throws std::runtime_error naming the
  /// place on failure (bad config is caught earlier by Options::validate()).
  virtual void start() = 0;
  /// Cancels all pending work at once; no handler is called afterwards.
  /// Idempotent; the destructor calls it.
  virtual void stop() = 0;
  virtual SourceCounters counters() const = 0;
};

/// Handlers check this before touching their source, so a source destroyed
/// with operations still queued in the io_context is never used.
class Liveness {
 public:
  std::weak_ptr<char> token() const { return token_; }

 private:
  std::shared_ptr<char> token_ = std::make_shared<char>(0);
};

}  // namespace wns::io

// systemd watchdog pings from a timer on a Boost.Asio io_context: the thread
// that runs the context also runs the service's handlers, so a handler that
// hangs stops the pings and systemd restarts the service.
#pragma once

#include "wns/service/notify.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

namespace wns::service {

class IoWatchdog {
 public:
  /// Starts pinging at watchdog.period() when the watchdog is enabled.
  IoWatchdog(boost::asio::io_context& io, WatchdogPing& watchdog) : timer_(io), watchdog_(watchdog) {
    if (watchdog_.enabled()) ping();
  }
  IoWatchdog(const IoWatchdog&) = delete;
  IoWatchdog& operator=(const IoWatchdog&) = delete;

 private:
  void ping() {
    watchdog_.kick();
    timer_.expires_after(watchdog_.period());
    timer_.async_wait([this](const boost::system::error_code& ec) {
      if (!ec) ping();
    });
  }

  boost::asio::steady_timer timer_;
  WatchdogPing& watchdog_;
};

}  // namespace wns::service

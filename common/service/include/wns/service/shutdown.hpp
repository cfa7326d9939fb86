// SIGINT and SIGTERM as a request to stop: a thread waits for the signals
// (blocked in every other thread) and calls the handler once.
#pragma once

#include <functional>
#include <thread>

namespace wns::service {

class ShutdownSignals {
 public:
  /// Blocks SIGINT and SIGTERM in the calling thread (call before any other
  /// thread starts) and starts the thread that waits for them.
  explicit ShutdownSignals(std::function<void(int signal)> on_signal);
  ~ShutdownSignals();
  ShutdownSignals(const ShutdownSignals&) = delete;
  ShutdownSignals& operator=(const ShutdownSignals&) = delete;
  int received() const { return received_; }

 private:
  std::function<void(int)> on_signal_;
  std::thread waiter_;
  volatile int received_ = 0;
};

/// On SIGSEGV, SIGBUS or SIGABRT, writes a backtrace to stderr before dying.
void install_crash_handler();

/// Exit statuses shared by the services.
enum ExitCode : int {
  kExitOk = 0,
  kExitRuntimeError = 1,
  kExitUsage = 2,
  kExitConfig = 3,
  kExitDds = 4,
  kExitInput = 5,
};

}  // namespace wns::service

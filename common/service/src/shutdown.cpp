#include "wns/service/shutdown.hpp"

#include <csignal>
#include <execinfo.h>
#include <pthread.h>
#include <unistd.h>

namespace wns::service {

namespace {
sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);  // used by the destructor to end the waiter
  return set;
}
}  // namespace

namespace {
void on_crash(int sig) {
  void* frames[64];
  const int n = backtrace(frames, 64);
  const char header[] = "fatal signal, backtrace:\n";
  (void)!write(STDERR_FILENO, header, sizeof header - 1);
  backtrace_symbols_fd(frames, n, STDERR_FILENO);
  signal(sig, SIG_DFL);
  raise(sig);
}
}  // namespace

void install_crash_handler() {
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT}) signal(sig, on_crash);
}

ShutdownSignals::ShutdownSignals(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  waiter_ = std::thread([this] {
    const sigset_t wait_set = stop_signals();
    int sig = 0;
    if (sigwait(&wait_set, &sig) == 0 && sig != SIGUSR1) {
      received_ = sig;
      on_signal_(sig);
    }
  });
}

ShutdownSignals::~ShutdownSignals() {
  if (received_ == 0) pthread_kill(waiter_.native_handle(), SIGUSR1);
  waiter_.join();
}

}  // namespace wns::service

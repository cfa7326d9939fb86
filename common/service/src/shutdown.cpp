#include "wns/service/shutdown.hpp"

#include <csignal>
#include <pthread.h>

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

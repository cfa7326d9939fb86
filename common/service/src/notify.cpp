#include "wns/service/notify.hpp"

#include "wns/service/log.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace wns::service {

namespace {

// Parses a positive decimal integer; false for anything else.
bool parse_positive(const char* text, unsigned long long& out) {
  if (text == nullptr || *text < '0' || *text > '9') return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtoull(text, &end, 10);
  return errno == 0 && *end == '\0' && out > 0;
}

}  // namespace

Notifier::Notifier(std::string socket_name, std::chrono::microseconds watchdog_interval)
    : socket_name_(std::move(socket_name)), watchdog_interval_(watchdog_interval) {}

Notifier Notifier::from_environment() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  std::string name = socket != nullptr ? socket : "";
  std::chrono::microseconds interval{0};
  unsigned long long usec = 0;
  if (parse_positive(std::getenv("WATCHDOG_USEC"), usec)) {
    // WATCHDOG_PID names the process the watchdog is meant for; a child that
    // inherited the environment must not take it over.
    unsigned long long pid = 0;
    const char* pid_text = std::getenv("WATCHDOG_PID");
    if (pid_text == nullptr || (parse_positive(pid_text, pid) && pid == static_cast<unsigned long long>(getpid()))) {
      interval = std::chrono::microseconds(static_cast<long long>(usec));
    }
  }
  return Notifier(std::move(name), interval);
}

bool Notifier::send(const std::string& state) const {
  if (!enabled()) return true;
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  // A name starting with '@' lives in the abstract namespace: sun_path starts
  // with a NUL and the address length counts exactly the name's bytes.
  const bool abstract = socket_name_[0] == '@';
  if (socket_name_.size() >= sizeof(address.sun_path) || (socket_name_[0] != '/' && !abstract)) {
    if (!warned_.exchange(true)) log_warn("NOTIFY_SOCKET '" + socket_name_ + "' is not a socket path or @name");
    return false;
  }
  std::memcpy(address.sun_path, socket_name_.data(), socket_name_.size());
  socklen_t length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + socket_name_.size());
  if (abstract) {
    address.sun_path[0] = '\0';
  } else {
    ++length;  // the terminating NUL of a path
  }
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    if (!warned_.exchange(true)) log_warn(std::string("sd_notify: socket: ") + std::strerror(errno));
    return false;
  }
  const ssize_t sent = sendto(fd, state.data(), state.size(), MSG_NOSIGNAL,
                              reinterpret_cast<const sockaddr*>(&address), length);
  const int error = errno;
  close(fd);
  if (sent != static_cast<ssize_t>(state.size())) {
    if (!warned_.exchange(true)) {
      log_warn("sd_notify to " + socket_name_ + " failed: " + (sent < 0 ? std::strerror(error) : "short write"));
    }
    return false;
  }
  return true;
}

bool Notifier::ready(const std::string& status_text) const {
  if (status_text.empty()) return send("READY=1");
  std::string line = status_text;
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  return send("READY=1\nSTATUS=" + line);
}

bool Notifier::status(const std::string& text) const {
  std::string line = text;
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  return send("STATUS=" + line);
}

bool Notifier::stopping() const { return send("STOPPING=1"); }
bool Notifier::watchdog() const { return send("WATCHDOG=1"); }

const Notifier& systemd_notifier() {
  static const Notifier notifier = Notifier::from_environment();
  return notifier;
}

WatchdogPing::WatchdogPing(const Notifier& notifier)
    : notifier_(notifier), last_ping_(Clock::time_point::min().time_since_epoch().count()) {
  if (notifier.enabled() && notifier.watchdog_interval().count() > 0) {
    period_ = std::chrono::duration_cast<Clock::duration>(notifier.watchdog_interval()) / 2;
  }
}

WatchdogPing::Clock::duration WatchdogPing::period() const {
  return enabled() ? period_ : std::chrono::duration_cast<Clock::duration>(std::chrono::seconds(1));
}

bool WatchdogPing::kick(Clock::time_point now) {
  if (!enabled()) return false;
  Clock::rep last = last_ping_.load();
  const Clock::rep now_rep = now.time_since_epoch().count();
  // The first kick always pings; later ones once a period has passed. The
  // compare-exchange lets only one of several threads kicking at once send.
  if (last != Clock::time_point::min().time_since_epoch().count() && now_rep - last < period_.count()) return false;
  if (!last_ping_.compare_exchange_strong(last, now_rep)) return false;
  notifier_.watchdog();
  return true;
}

}  // namespace wns::service

// sd_notify datagrams checked on a unix datagram socket the test binds, at a
// filesystem path and in the abstract namespace, with NOTIFY_SOCKET and
// WATCHDOG_USEC set in the environment as systemd sets them.
#include "wns/service/notify.hpp"

#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace {

using wns::service::Notifier;
using wns::service::WatchdogPing;
using namespace std::chrono_literals;

// A datagram socket bound where a service manager would listen.
class Listener {
 public:
  /// name: a path, or "@name" for the abstract namespace.
  explicit Listener(std::string name) : name_(std::move(name)) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::memcpy(a.sun_path, name_.data(), name_.size());
    socklen_t length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + name_.size());
    if (name_[0] == '@') {
      a.sun_path[0] = '\0';
    } else {
      ++length;
      unlink(name_.c_str());
    }
    if (bind(fd_, reinterpret_cast<const sockaddr*>(&a), length) != 0) {
      throw std::runtime_error("bind " + name_ + ": " + std::strerror(errno));
    }
    timeval tv{2, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~Listener() {
    close(fd_);
    if (name_[0] != '@') unlink(name_.c_str());
  }
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  /// The next datagram (waiting up to 2 s), or "<none>".
  std::string next() { return receive(0); }
  /// A datagram already queued, or "<none>" at once.
  std::string queued() { return receive(MSG_DONTWAIT); }

 private:
  std::string receive(int flags) {
    char buffer[4096];
    const ssize_t n = recv(fd_, buffer, sizeof buffer, flags);
    return n < 0 ? std::string("<none>") : std::string(buffer, static_cast<std::size_t>(n));
  }
  std::string name_;
  int fd_ = -1;
};

std::string unique_name(const std::string& tag) { return "wns-notify-test-" + tag + "-" + std::to_string(getpid()); }

class NotifyEnvironment : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
  }
  void TearDown() override { SetUp(); }
};

TEST_F(NotifyEnvironment, ReadyWithStatusReachesAPathSocketAsOneDatagram) {
  const std::string path = std::string("/tmp/") + unique_name("path");
  Listener listener(path);
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  const Notifier n = Notifier::from_environment();
  ASSERT_TRUE(n.enabled());
  EXPECT_EQ(n.socket_name(), path);
  EXPECT_TRUE(n.ready("publishing steps"));
  EXPECT_EQ(listener.next(), "READY=1\nSTATUS=publishing steps");
  EXPECT_TRUE(n.ready());
  EXPECT_EQ(listener.next(), "READY=1");
}

TEST_F(NotifyEnvironment, AnAtNameIsSentToTheAbstractNamespace) {
  const std::string name = "@" + unique_name("abstract");
  Listener listener(name);
  setenv("NOTIFY_SOCKET", name.c_str(), 1);
  const Notifier n = Notifier::from_environment();
  EXPECT_TRUE(n.status("line one\nline two"));
  EXPECT_EQ(listener.next(), "STATUS=line one line two");
  EXPECT_TRUE(n.stopping());
  EXPECT_EQ(listener.next(), "STOPPING=1");
  EXPECT_TRUE(n.watchdog());
  EXPECT_EQ(listener.next(), "WATCHDOG=1");
}

TEST_F(NotifyEnvironment, WithoutNotifySocketNothingIsSentAndCallsSucceed) {
  setenv("WATCHDOG_USEC", "1000000", 1);
  const Notifier n = Notifier::from_environment();
  EXPECT_FALSE(n.enabled());
  EXPECT_TRUE(n.ready("x"));
  EXPECT_TRUE(n.watchdog());
  WatchdogPing ping(n);
  EXPECT_FALSE(ping.enabled());
  EXPECT_FALSE(ping.kick());
  EXPECT_EQ(ping.period(), std::chrono::steady_clock::duration(1s));
}

TEST_F(NotifyEnvironment, ASocketThatIsNotThereGivesFalse) {
  const std::string path = std::string("/tmp/") + unique_name("missing");
  unlink(path.c_str());
  setenv("NOTIFY_SOCKET", path.c_str(), 1);
  const Notifier n = Notifier::from_environment();
  EXPECT_TRUE(n.enabled());
  EXPECT_FALSE(n.ready());
  setenv("NOTIFY_SOCKET", "relative/name", 1);
  EXPECT_FALSE(Notifier::from_environment().ready());
}

TEST_F(NotifyEnvironment, WatchdogIntervalComesFromWatchdogUsecForThisProcessOnly) {
  setenv("NOTIFY_SOCKET", "@unused", 1);
  setenv("WATCHDOG_USEC", "3000000", 1);
  EXPECT_EQ(Notifier::from_environment().watchdog_interval(), 3s);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  EXPECT_EQ(Notifier::from_environment().watchdog_interval(), 3s);
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);
  EXPECT_EQ(Notifier::from_environment().watchdog_interval(), 0us);
  unsetenv("WATCHDOG_PID");
  for (const char* bad : {"0", "-5", "abc", "12x", ""}) {
    setenv("WATCHDOG_USEC", bad, 1);
    EXPECT_EQ(Notifier::from_environment().watchdog_interval(), 0us) << "WATCHDOG_USEC=" << bad;
  }
}

TEST_F(NotifyEnvironment, KickPingsAtHalfTheIntervalAndNotBetween) {
  const std::string name = "@" + unique_name("kick");
  Listener listener(name);
  setenv("NOTIFY_SOCKET", name.c_str(), 1);
  setenv("WATCHDOG_USEC", "2000000", 1);
  const Notifier n = Notifier::from_environment();
  WatchdogPing ping(n);
  ASSERT_TRUE(ping.enabled());
  EXPECT_EQ(ping.period(), std::chrono::steady_clock::duration(1s));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(ping.kick(t0));
  EXPECT_EQ(listener.next(), "WATCHDOG=1");
  EXPECT_FALSE(ping.kick(t0 + 400ms));
  EXPECT_FALSE(ping.kick(t0 + 999ms));
  EXPECT_EQ(listener.queued(), "<none>");
  EXPECT_TRUE(ping.kick(t0 + 1000ms));
  EXPECT_EQ(listener.next(), "WATCHDOG=1");
  EXPECT_FALSE(ping.kick(t0 + 1500ms));
  EXPECT_TRUE(ping.kick(t0 + 2100ms));
  EXPECT_EQ(listener.next(), "WATCHDOG=1");
  EXPECT_EQ(listener.queued(), "<none>");
}

TEST_F(NotifyEnvironment, WatchdogPingSendsNothingWhenNobodyKicks) {
  // A stalled main loop must let the watchdog fire: no thread pings on its own.
  const std::string name = "@" + unique_name("stall");
  Listener listener(name);
  setenv("NOTIFY_SOCKET", name.c_str(), 1);
  setenv("WATCHDOG_USEC", "100000", 1);
  const Notifier n = Notifier::from_environment();
  WatchdogPing ping(n);
  ASSERT_EQ(ping.period(), std::chrono::steady_clock::duration(50ms));
  EXPECT_TRUE(ping.kick());
  EXPECT_EQ(listener.next(), "WATCHDOG=1");
  usleep(300000);  // six periods without a kick
  EXPECT_EQ(listener.queued(), "<none>");
}

}  // namespace

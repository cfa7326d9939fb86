#include "wns/service/log.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>

namespace wns::service {

namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::kInfo)};
std::string g_name = "wns";
std::mutex g_mutex;
const char* kNames[] = {"error", "warn", "info", "debug"};
}  // namespace

bool parse_log_level(const std::string& text, LogLevel& level) {
  for (int i = 0; i < 4; ++i) {
    if (text == kNames[i]) {
      level = static_cast<LogLevel>(i);
      return true;
    }
  }
  return false;
}

void set_log_level(LogLevel level) { g_level = static_cast<int>(level); }
void set_log_name(const std::string& process_name) { g_name = process_name; }

void log(LogLevel level, const std::string& message) {
  if (static_cast<int>(level) > g_level.load()) return;
  const double t = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "%.3f %s %s: %s\n", t, g_name.c_str(), kNames[static_cast<int>(level)], message.c_str());
}

}  // namespace wns::service

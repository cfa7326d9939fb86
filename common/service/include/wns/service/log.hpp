// Levelled log lines on stderr for the services (the navigation core never logs).
#pragma once

#include <string>

namespace wns::service {

enum class LogLevel { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

/// Parses "error", "warn", "info" or "debug"; returns false otherwise.
bool parse_log_level(const std::string& text, LogLevel& level);
void set_log_level(LogLevel level);
void set_log_name(const std::string& process_name);
void log(LogLevel level, const std::string& message);

inline void log_error(const std::string& m) { log(LogLevel::kError, m); }
inline void log_warn(const std::string& m) { log(LogLevel::kWarn, m); }
inline void log_info(const std::string& m) { log(LogLevel::kInfo, m); }
inline void log_debug(const std::string& m) { log(LogLevel::kDebug, m); }

}  // namespace wns::service

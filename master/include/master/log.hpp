#pragma once
// What the master and the FMUs say on stderr, filtered by one level.
#include <string>

namespace lwr::master {

enum class LogLevel { error, warning, info, debug };

struct LogSettings {
  /// messages below this level are dropped (FMU messages with status fmi2OK count as info)
  LogLevel level = LogLevel::warning;
  /// trace every fmi2 call with its arguments and status
  bool fmi_calls = false;
};

/// "error", "warning", "info" or "debug"; anything else is an empty optional-like false.
bool parse_log_level(const std::string& text, LogLevel& level);

/// Writes one line to stderr in a single call, so that lines from threads do not interleave.
void log_line(const std::string& line);

}  // namespace lwr::master

#pragma once
// Library code never prints: it reports through these callbacks, and the
// caller (a driver, a test, a user's program) decides what to show.

#include <functional>
#include <string>

namespace libopt {

enum class LogLevel { kDebug, kInfo, kWarning };

// Receives log lines from a solver (e.g. Ipopt's iteration output).
using LogCallback = std::function<void(LogLevel level, const std::string& line)>;

// Calls `log` if it is set.
inline void log_if(const LogCallback& log, LogLevel level, const std::string& line) {
  if (log) log(level, line);
}

}  // namespace libopt

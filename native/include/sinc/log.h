// One logging callback for the whole library (library code never prints directly).
#pragma once
#include <functional>
#include <string>

namespace sinc {

enum LogLevel { SINC_LOG_DEBUG = 0, SINC_LOG_INFO = 1, SINC_LOG_WARN = 2, SINC_LOG_ERROR = 3 };

using LogCallback = std::function<void(LogLevel, const std::string&)>;

// Replace the log sink; an empty callback silences the library. Default: stderr for >= WARN.
void log_set_callback(LogCallback callback);
void log_message(LogLevel level, const std::string& message);

}  // namespace sinc

#include "sinc/log.h"

#include <cstdio>
#include <mutex>

namespace sinc {
namespace {
std::mutex g_log_mutex;
LogCallback& sink() {
  static LogCallback cb = [](LogLevel level, const std::string& msg) {
    if (level >= SINC_LOG_WARN) std::fprintf(stderr, "sinc: %s\n", msg.c_str());
  };
  return cb;
}
}  // namespace

void log_set_callback(LogCallback callback) {
  std::lock_guard<std::mutex> lock(g_log_mutex);
  sink() = std::move(callback);
}

void log_message(LogLevel level, const std::string& message) {
  std::lock_guard<std::mutex> lock(g_log_mutex);
  if (sink()) sink()(level, message);
}

}  // namespace sinc

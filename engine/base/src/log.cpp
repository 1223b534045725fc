// Default stderr sink and the global, thread-safe sink/level state.
#include "brume/base/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <utility>

namespace brume {
namespace {

std::mutex& sink_mutex() {
  static std::mutex m;
  return m;
}
LogSink& sink_slot() {
  static LogSink sink;
  return sink;
}
std::atomic<LogLevel>& level_slot() {
  static std::atomic<LogLevel> level{LogLevel::info};
  return level;
}

}  // namespace

std::string_view to_string(LogLevel level) {
  switch (level) {
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warn: return "warn";
    case LogLevel::error: return "error";
    case LogLevel::off: return "off";
  }
  return "?";
}

LogSink set_log_sink(LogSink sink) {
  std::lock_guard lock(sink_mutex());
  return std::exchange(sink_slot(), std::move(sink));
}

void set_log_level(LogLevel level) { level_slot().store(level, std::memory_order_relaxed); }
LogLevel log_level() { return level_slot().load(std::memory_order_relaxed); }

void log_message(LogLevel level, std::string_view message) {
  if (level < log_level()) return;
  std::lock_guard lock(sink_mutex());
  if (sink_slot()) {
    sink_slot()(level, message);
    return;
  }
  std::fprintf(stderr, "[brume %.*s] %.*s\n", static_cast<int>(to_string(level).size()),
               to_string(level).data(), static_cast<int>(message.size()), message.data());
}

}  // namespace brume

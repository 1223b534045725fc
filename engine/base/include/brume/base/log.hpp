// Logging: levels, a replaceable sink (host engines route Brume's log into theirs), printf-free formatting.
#pragma once

#include <fmt/format.h>
#include <functional>
#include <string>
#include <string_view>

namespace brume {

enum class LogLevel { debug = 0, info = 1, warn = 2, error = 3, off = 4 };

std::string_view to_string(LogLevel level);

// The sink receives whole lines; it may be called from any thread (calls are serialised).
using LogSink = std::function<void(LogLevel, std::string_view message)>;

// Replaces the sink (nullptr restores the default, stderr) and returns the previous one.
LogSink set_log_sink(LogSink sink);
void set_log_level(LogLevel level);
LogLevel log_level();
void log_message(LogLevel level, std::string_view message);

template <class... Args>
void log(LogLevel level, fmt::format_string<Args...> fmt, Args&&... args) {
  if (level < log_level()) return;
  log_message(level, fmt::format(fmt, std::forward<Args>(args)...));
}

}  // namespace brume

#define BRUME_LOG_DEBUG(...) ::brume::log(::brume::LogLevel::debug, __VA_ARGS__)
#define BRUME_LOG_INFO(...) ::brume::log(::brume::LogLevel::info, __VA_ARGS__)
#define BRUME_LOG_WARN(...) ::brume::log(::brume::LogLevel::warn, __VA_ARGS__)
#define BRUME_LOG_ERROR(...) ::brume::log(::brume::LogLevel::error, __VA_ARGS__)

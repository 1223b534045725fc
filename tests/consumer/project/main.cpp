// Uses installed Brume headers and libraries: a Result round trip and the log sink a host engine would set.
#include <brume/base/error.hpp>
#include <brume/base/log.hpp>

#include <cstdio>
#include <string>

int main() {
  std::string captured;
  brume::set_log_sink([&](brume::LogLevel, std::string_view m) { captured = m; });
  BRUME_LOG_INFO("hello from {}", "brume");
  brume::Result<int> r = brume::make_error(3, "bad {}", "value");
  if (captured != "hello from brume" || r.ok() || r.error().code != 3) return 1;
  std::printf("consumer linked Brume: %s\n", captured.c_str());
  return 0;
}

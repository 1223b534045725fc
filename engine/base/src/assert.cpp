// Assertion failure: log through the sink (so host engines see it), then abort.
#include "brume/base/assert.hpp"

#include <cstdlib>

#include "brume/base/log.hpp"

namespace brume::detail {

void assert_failed(const char* condition, const char* message, const char* file, int line) {
  log(LogLevel::error, "assertion failed: {} ({}) at {}:{}", condition, message, file, line);
  std::abort();
}

}  // namespace brume::detail

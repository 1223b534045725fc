// BRUME_ASSERT: programming errors (broken invariants) abort with the condition, file and line.
// Errors a user can cause (bad files, bad parameters) are never asserted: they return brume::Error.
#pragma once

namespace brume::detail {
[[noreturn]] void assert_failed(const char* condition, const char* message, const char* file, int line);
}

#define BRUME_ASSERT(cond, ...)                                                          \
  do {                                                                                   \
    if (!(cond)) [[unlikely]]                                                            \
      ::brume::detail::assert_failed(#cond, "" __VA_ARGS__, __FILE__, __LINE__);         \
  } while (0)

#define BRUME_UNREACHABLE(msg) ::brume::detail::assert_failed("unreachable", msg, __FILE__, __LINE__)

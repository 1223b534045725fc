// Bytes currently allocated through operator new, across all threads. Linked only into the soak
// test's executable, which replaces the global operator new and delete to count them.
#pragma once

#include <cstdint>

namespace brume::test {

[[nodiscard]] std::int64_t live_heap_bytes();
[[nodiscard]] std::int64_t heap_allocations();  // operator new calls so far

}  // namespace brume::test

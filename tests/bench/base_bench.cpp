// Benchmarks of engine/base: the generation-checked slot pool behind every handle type.
#include <benchmark/benchmark.h>

#include "brume/base/slot_pool.hpp"

namespace {

struct Tag {};

void slot_pool_insert_erase(benchmark::State& state) {
  brume::SlotPool<int, Tag> pool;
  for (auto _ : state) {
    auto h = pool.insert(1);
    benchmark::DoNotOptimize(pool.get(h));
    pool.erase(h);
  }
}
BENCHMARK(slot_pool_insert_erase)->Name("base/slot_pool/insert_erase");

}  // namespace

// Benchmarks of engine/jobs: per-job overhead of empty jobs and parallel_for scaling on a compute kernel.
//
// Names carry no "/real_time" suffix: the "Time" column is wall-clock time either way (the CPU
// column is the calling thread's). Thread counts: "threads:N" is JobSystem::thread_count() = N, i.e. N - 1 workers plus the calling
// thread, which helps while it waits (enkiTS counts the same way). jobs/empty/10k uses
// worker_threads = 2 (3 threads on this 2-core machine); .../workers:1 is the 2-thread variant and
// .../workers:0 serial mode (one thread, jobs run inside submit).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "brume/jobs/job_system.hpp"

namespace {

using brume::jobs::JobHandle;
using brume::jobs::JobSystem;
using brume::jobs::JobSystemDesc;

void run_empty_jobs(benchmark::State& state, std::uint32_t workers) {
  constexpr int kJobs = 10000;
  JobSystem js(JobSystemDesc{.worker_threads = workers});
  std::vector<JobHandle> handles(kJobs);
  double wall_ns = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kJobs; ++i) handles[i] = js.submit([] {});
    for (int i = 0; i < kJobs; ++i) js.wait(handles[i]);
    wall_ns += std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  }
  state.SetItemsProcessed(state.iterations() * kJobs);
  // Wall-clock ns per job (the "Time" column / 10k): the figure the 300 ns bound is stated in.
  state.counters["wall_ns_per_job"] =
      benchmark::Counter(wall_ns / kJobs, benchmark::Counter::kAvgIterations);
}
void jobs_empty_10k(benchmark::State& state) { run_empty_jobs(state, 2); }
void jobs_empty_10k_workers1(benchmark::State& state) { run_empty_jobs(state, 1); }
void jobs_empty_10k_serial(benchmark::State& state) { run_empty_jobs(state, 0); }
BENCHMARK(jobs_empty_10k)->Name("jobs/empty/10k")->Unit(benchmark::kMicrosecond);
BENCHMARK(jobs_empty_10k_workers1)->Name("jobs/empty/10k/workers:1")->Unit(benchmark::kMicrosecond);
BENCHMARK(jobs_empty_10k_serial)->Name("jobs/empty/10k/workers:0")->Unit(benchmark::kMicrosecond);

// Compute-bound: a few dozen flops per element, no memory traffic beyond one float written.
void parallel_for_1m(benchmark::State& state) {
  const auto threads = static_cast<std::uint32_t>(state.range(0));
  constexpr std::uint32_t kCount = 1u << 20;
  JobSystem js(JobSystemDesc{.worker_threads = threads - 1});
  std::vector<float> out(kCount);
  for (auto _ : state) {
    js.parallel_for(kCount, 4096, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t i = b; i < e; ++i) {
        float x = float(i) * 1e-6f;
        for (int k = 0; k < 16; ++k) x = x * 0.999f + std::sqrt(x + 1.0f);
        out[i] = x;
      }
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * kCount);
}
BENCHMARK(parallel_for_1m)
    ->Name("jobs/parallel_for/1M")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);

}  // namespace

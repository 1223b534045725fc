// JobSystem: a fixed pool of workers with work stealing, parallel_for, job graphs, one pinned GL thread.
//
// Guarantees:
//  * parallel_for(count, grain, fn): calls fn(begin, end) over [0, count) in chunks of `grain`
//    (the last may be shorter). Chunk boundaries depend only on count and grain, never on the
//    thread count or timing, so a kernel that writes out[i] from in[i] is bit-identical for 1, 2
//    or 8 threads. Blocks until every chunk ran; the caller helps. The first exception thrown by
//    a chunk is re-thrown here.
//  * submit(fn, deps) runs fn after every job in deps finished; wait(h) helps run other jobs
//    rather than spin idle and re-throws fn's exception.
//  * submit_pinned(fn) runs fn on the pinned thread (the one that owns the GL context).
//  * JobSystemDesc{.worker_threads = 0} is serial mode: everything runs on the calling thread in
//    submission order (deterministic, for tests and debugging).
//
// Further guarantees:
//  * Thread count: thread_count() = worker_threads + 1, the caller of wait()/parallel_for()
//    helping. The pinned thread is not counted: it runs only pinned jobs.
//  * pinned_thread = false: pinned jobs run on the thread that constructed the JobSystem (the
//    "owner", e.g. a test's main thread holding the GL context) whenever it waits or helps.
//    Waiting for a pinned job from another thread then needs the owner to be waiting too.
//  * Errors: a job that throws is kept with its exception until someone waits on it; its
//    dependents do not run and carry the same exception, so waiting on the last job of a
//    graph re-throws the first failure. A job that finished without error is recycled at
//    once: waiting on its (now stale) handle returns immediately. Only the first waiter of a
//    failed job receives the exception. Uncollected exceptions are logged by the destructor.
//  * Serial mode runs a job inside submit() (its dependencies, submitted earlier, have run).
//  * JobSystem(HostScheduler&) runs every ready job through a host engine's scheduler.
//  * The destructor runs every job still outstanding before it returns.
//  * submit/submit_pinned/wait/parallel_for may be called from any thread, jobs included
//    (nested parallel_for is fine: the waiting job's thread helps).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "brume/jobs/host_scheduler.hpp"

namespace brume::jobs {

struct JobSystemDesc {
  std::uint32_t worker_threads = 0;  // threads besides the caller; 0 = serial mode
  bool pinned_thread = false;        // start a dedicated pinned thread for GL work
};

struct JobHandle {
  std::uint32_t index = 0xffffffffu;
  std::uint32_t generation = 0;
  [[nodiscard]] bool valid() const { return index != 0xffffffffu; }
};

class JobSystem {
 public:
  explicit JobSystem(const JobSystemDesc& desc = {});
  // Runs jobs on a host engine's scheduler; `host` must outlive the JobSystem.
  explicit JobSystem(HostScheduler& host);
  ~JobSystem();
  JobSystem(const JobSystem&) = delete;
  JobSystem& operator=(const JobSystem&) = delete;

  // Workers plus the calling thread (1 in serial mode).
  [[nodiscard]] std::uint32_t thread_count() const;

  void parallel_for(std::uint32_t count, std::uint32_t grain,
                    const std::function<void(std::uint32_t begin, std::uint32_t end)>& fn);

  JobHandle submit(std::function<void()> fn, std::span<const JobHandle> deps = {});
  JobHandle submit_pinned(std::function<void()> fn, std::span<const JobHandle> deps = {});
  void wait(JobHandle handle);

  // True when constructed with worker_threads = 0 (and no host scheduler).
  [[nodiscard]] bool serial() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace brume::jobs

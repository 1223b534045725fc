// HostScheduler: the interface a host engine implements to run Brume's jobs on its own threads.
//
// Brume keeps the job graph (dependencies, handles, error propagation) and hands the host only
// tasks that are ready to run. A JobSystem built on a HostScheduler starts no threads of its own.
#pragma once

#include <cstdint>
#include <functional>

namespace brume::jobs {

class HostScheduler {
 public:
  virtual ~HostScheduler() = default;

  // Threads that may run tasks concurrently (reported by JobSystem::thread_count()).
  [[nodiscard]] virtual std::uint32_t thread_count() const = 0;

  // Runs `task` once, on any host thread, at any later time (or inline). Must not drop it.
  virtual void schedule(std::function<void()> task) = 0;

  // Runs `task` once on the host thread that owns the GL context.
  virtual void schedule_pinned(std::function<void()> task) = 0;

  // Called by a Brume thread that waits: run one pending host task if there is one and return
  // true, else return false (Brume then yields). Hosts that cannot help return false.
  virtual bool help_one() = 0;
};

}  // namespace brume::jobs

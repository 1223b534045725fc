// SpinLock: a tiny test-and-test-and-set lock for the job system's short critical sections.
#pragma once

#include <atomic>
#include <thread>

namespace brume::jobs::detail {

// Critical sections here are a few instructions (push/pop an index), so a futex-backed mutex
// would cost more in its syscall path than the work it protects.
class SpinLock {
 public:
  void lock() noexcept {
    for (unsigned spins = 0;; ++spins) {
      if (!flag_.exchange(true, std::memory_order_acquire)) return;
      while (flag_.load(std::memory_order_relaxed)) {
        if (++spins > 64) std::this_thread::yield();  // the holder may be descheduled (2 cores)
      }
    }
  }
  void unlock() noexcept { flag_.store(false, std::memory_order_release); }

 private:
  std::atomic<bool> flag_{false};
};

}  // namespace brume::jobs::detail

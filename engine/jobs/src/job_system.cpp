// JobSystem implementation: chunked job slots, per-thread stealing deques, sleeping on condvars.
#include "brume/jobs/job_system.hpp"

#include <algorithm>
#include <array>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "brume/base/assert.hpp"
#include "brume/base/log.hpp"
#include "spin_lock.hpp"

namespace brume::jobs {

namespace {

constexpr std::uint32_t kChunkBits = 12;
constexpr std::uint32_t kChunkSize = 1u << kChunkBits;
constexpr std::uint32_t kMaxChunks = 1024;  // 4M jobs in flight at most
constexpr unsigned kSpinsBeforeSleep = 4096;
constexpr std::size_t kStealBatch = 16;

struct Job {
  std::function<void()> fn;
  std::atomic<std::uint32_t> generation{1};  // 0 never names a live job
  std::atomic<std::uint32_t> pending{0};     // unfinished dependencies (+1 while submitting)
  std::atomic<bool> finished{false};
  bool pinned = false;
  detail::SpinLock lock;                  // guards successors, error, finished transitions
  std::exception_ptr error;               // own failure or inherited from a dependency
  std::vector<std::uint32_t> successors;  // jobs whose pending count this job holds
};

struct alignas(64) WorkQueue {
  detail::SpinLock lock;
  std::deque<std::uint32_t> items;  // the owner works at the back, thieves take the front
};

constexpr std::size_t kFreeBatch = 256;

// Per thread slot (same numbering as the queues): a cache of free job slots, so allocating and
// recycling rarely touch the shared free list, and job counters that no other thread writes.
struct alignas(64) ThreadState {
  detail::SpinLock lock;  // uncontended except on queue 0, which every non-worker thread shares
  std::vector<std::uint32_t> free;
  std::atomic<std::uint64_t> submitted{0};
  std::atomic<std::uint64_t> finished{0};
};

}  // namespace

struct JobSystem::Impl {
  std::uint32_t workers = 0;
  bool serial = false;
  HostScheduler* host = nullptr;
  std::thread::id owner;

  std::array<std::atomic<Job*>, kMaxChunks> chunks{};
  detail::SpinLock slot_lock;
  std::vector<std::uint32_t> free_slots;
  std::uint32_t slot_count = 0;

  // queues[0] takes pushes from every thread that is not a worker; queues[1 + w] is worker w's.
  std::vector<WorkQueue> queues;
  std::vector<ThreadState> states;
  std::vector<std::thread> threads;

  std::mutex sleep_mutex;
  std::condition_variable worker_cv;
  std::condition_variable waiter_cv;
  std::atomic<std::uint32_t> worker_sleepers{0};
  std::atomic<std::uint32_t> waiter_sleepers{0};
  std::atomic<std::uint64_t> epoch{0};  // bumped whenever work appears or a job finishes
  bool stop = false;                    // guarded by sleep_mutex

  // Pinned jobs: served by the dedicated pinned thread, or by the owner thread when there is none.
  std::mutex pinned_mutex;
  std::condition_variable pinned_cv;
  std::deque<std::uint32_t> pinned_queue;
  bool pinned_stop = false;
  bool has_pinned_thread = false;
  std::thread pinned_thread;
  std::thread::id pinned_id;

  static thread_local Impl* tl_system;
  static thread_local std::uint32_t tl_queue;

  Job& job(std::uint32_t index) {
    Job* chunk = chunks[index >> kChunkBits].load(std::memory_order_acquire);
    return chunk[index & (kChunkSize - 1)];
  }
  Job* find(std::uint32_t index) {
    if ((index >> kChunkBits) >= kMaxChunks) return nullptr;
    Job* chunk = chunks[index >> kChunkBits].load(std::memory_order_acquire);
    return chunk ? &chunk[index & (kChunkSize - 1)] : nullptr;
  }

  std::uint32_t allocate() {
    ThreadState& ts = states[self_queue()];
    std::lock_guard local(ts.lock);
    if (ts.free.empty()) refill(ts.free);
    const std::uint32_t index = ts.free.back();
    ts.free.pop_back();
    return index;
  }

  void refill(std::vector<std::uint32_t>& out) {
    std::lock_guard lk(slot_lock);
    if (free_slots.empty()) {
      BRUME_ASSERT(slot_count < kChunkSize * kMaxChunks, "more than 4M jobs in flight");
      const std::uint32_t c = slot_count >> kChunkBits;
      chunks[c].store(new Job[kChunkSize], std::memory_order_release);
      free_slots.reserve(free_slots.size() + kChunkSize);
      for (std::uint32_t i = kChunkSize; i-- > 0;) free_slots.push_back(slot_count + i);
      slot_count += kChunkSize;
    }
    const std::size_t take = std::min(kFreeBatch, free_slots.size());
    out.insert(out.end(), free_slots.end() - static_cast<std::ptrdiff_t>(take), free_slots.end());
    free_slots.resize(free_slots.size() - take);
  }

  void release(std::uint32_t index) {
    Job& j = job(index);
    {
      // Under the lock: a concurrent submit() may be inspecting this job as a dependency.
      std::lock_guard lk(j.lock);
      j.successors.clear();
      j.error = nullptr;
      j.generation.fetch_add(1, std::memory_order_acq_rel);  // every handle to it is stale now
    }
    ThreadState& ts = states[self_queue()];
    std::lock_guard local(ts.lock);
    ts.free.push_back(index);
    if (ts.free.size() >= 2 * kFreeBatch) {  // consumers of jobs hand slots back to producers
      std::lock_guard lk(slot_lock);
      free_slots.insert(free_slots.end(), ts.free.end() - kFreeBatch, ts.free.end());
      ts.free.resize(ts.free.size() - kFreeBatch);
    }
  }

  [[nodiscard]] std::uint64_t live() const {
    std::uint64_t submitted = 0, finished = 0;
    for (const ThreadState& ts : states) finished += ts.finished.load(std::memory_order_acquire);
    for (const ThreadState& ts : states) submitted += ts.submitted.load(std::memory_order_acquire);
    return submitted - finished;
  }

  std::uint32_t self_queue() const { return tl_system == this ? tl_queue : 0; }
  bool on_pinned_server() const {
    if (has_pinned_thread) return false;  // the dedicated thread drains pinned work itself
    return std::this_thread::get_id() == owner;
  }

  // Pairs with the sleepers' "count myself, then look for work" (Dekker style, both seq_cst):
  // either this sees the sleeper, or the sleeper sees the new work. The epoch is bumped under the
  // mutex, which the sleeper holds from reading the epoch until it blocks.
  void wake_sleepers() {
    std::atomic_thread_fence(std::memory_order_seq_cst);
    const bool workers_asleep = worker_sleepers.load(std::memory_order_seq_cst) > 0;
    const bool waiters_asleep = waiter_sleepers.load(std::memory_order_seq_cst) > 0;
    if (workers_asleep || waiters_asleep) {
      {
        std::lock_guard lk(sleep_mutex);
        epoch.fetch_add(1, std::memory_order_seq_cst);
      }
      if (workers_asleep) worker_cv.notify_one();
      if (waiters_asleep) waiter_cv.notify_all();
    }
  }

  void make_ready(std::uint32_t index) {
    Job& j = job(index);
    if (host) {
      auto task = [this, index] { execute(index); };
      if (j.pinned) host->schedule_pinned(task);
      else host->schedule(task);
      return;
    }
    if (j.pinned) {
      if (serial && (!has_pinned_thread || std::this_thread::get_id() == pinned_id)) {
        execute(index);
        return;
      }
      const std::uint32_t generation = j.generation.load(std::memory_order_relaxed);
      {
        std::lock_guard lk(pinned_mutex);
        pinned_queue.push_back(index);
      }
      pinned_cv.notify_one();
      wake_sleepers();  // the owner may be asleep in wait() and serve pinned jobs
      if (serial) {
        // Serial mode keeps submission order: the caller blocks until the pinned thread is done,
        // so no job ever becomes ready on the pinned thread and runs there by accident.
        help_until([&] {
          return j.generation.load(std::memory_order_acquire) != generation ||
                 j.finished.load(std::memory_order_acquire);
        });
      }
      return;
    }
    if (serial) {
      execute(index);
      return;
    }
    WorkQueue& q = queues[self_queue()];
    {
      std::lock_guard lk(q.lock);
      q.items.push_back(index);
    }
    wake_sleepers();
  }

  void execute(std::uint32_t index) {
    Job& j = job(index);
    // No lock: every write of an inherited error happened before this job became ready (through
    // the pending count or the queue lock), and nothing else writes it until finish().
    if (!j.error) {  // a dependency failed: do not run, carry its exception
      try {
        j.fn();
      } catch (...) {
        std::lock_guard lk(j.lock);
        j.error = std::current_exception();
      }
    }
    j.fn = nullptr;  // release captures now, not when the slot is reused
    finish(index);
  }

  void finish(std::uint32_t index) {
    Job& j = job(index);
    std::exception_ptr error;
    {
      std::lock_guard lk(j.lock);
      j.finished.store(true, std::memory_order_release);
      error = j.error;
    }
    // No one appends to successors once finished is set (submit checks it under the lock).
    for (std::uint32_t s : j.successors) {
      Job& sj = job(s);
      if (error) {
        std::lock_guard lk(sj.lock);
        if (!sj.error) sj.error = error;
      }
      if (sj.pending.fetch_sub(1, std::memory_order_acq_rel) == 1) make_ready(s);
    }
    if (!error) release(index);  // failed jobs stay until a waiter collects the exception
    states[self_queue()].finished.fetch_add(1, std::memory_order_acq_rel);
    wake_sleepers();  // a thread may sleep in wait() for exactly this job
  }

  bool pop_pinned() {
    std::uint32_t index;
    {
      std::lock_guard lk(pinned_mutex);
      if (pinned_queue.empty()) return false;
      index = pinned_queue.front();
      pinned_queue.pop_front();
    }
    execute(index);
    return true;
  }

  // Runs one ready job: own queue first (newest, cache-warm), then steals the oldest elsewhere.
  bool try_run_one() {
    if (host) return host->help_one();
    if (on_pinned_server() && pop_pinned()) return true;
    const auto n = static_cast<std::uint32_t>(queues.size());
    const std::uint32_t self = self_queue();
    std::uint32_t index = 0;
    bool found = false;
    {
      WorkQueue& q = queues[self];
      std::lock_guard lk(q.lock);
      if (!q.items.empty()) {
        index = q.items.back();
        q.items.pop_back();
        found = true;
      }
    }
    // Steal half of the victim's oldest jobs (up to kStealBatch): one lock round-trip on a
    // contended queue then feeds several jobs, and the rest become stealable from us.
    std::array<std::uint32_t, kStealBatch> stolen;
    std::size_t taken = 0;
    for (std::uint32_t k = 1; !found && k < n; ++k) {
      WorkQueue& q = queues[(self + k) % n];
      std::lock_guard lk(q.lock);
      if (!q.items.empty()) {
        taken = std::clamp<std::size_t>(q.items.size() / 2, 1, kStealBatch);
        std::copy_n(q.items.begin(), taken, stolen.begin());
        q.items.erase(q.items.begin(), q.items.begin() + static_cast<std::ptrdiff_t>(taken));
        index = stolen[0];
        found = true;
      }
    }
    if (!found) return false;
    if (taken > 1) {
      WorkQueue& own = queues[self];
      std::lock_guard lk(own.lock);
      // Oldest last, so the owner (who pops the back) runs them in their original order.
      for (std::size_t t = taken; t-- > 1;) own.items.push_back(stolen[t]);
    }
    execute(index);
    return true;
  }

  bool any_work() {
    if (on_pinned_server()) {
      std::lock_guard lk(pinned_mutex);
      if (!pinned_queue.empty()) return true;
    }
    for (WorkQueue& q : queues) {
      std::lock_guard lk(q.lock);
      if (!q.items.empty()) return true;
    }
    return false;
  }

  void worker_main(std::uint32_t w) {
    tl_system = this;
    tl_queue = 1 + w;
    unsigned idle = 0;
    for (;;) {
      if (try_run_one()) {
        idle = 0;
        continue;
      }
      if (++idle < kSpinsBeforeSleep) {
        std::this_thread::yield();
        continue;
      }
      std::unique_lock lk(sleep_mutex);
      worker_sleepers.fetch_add(1, std::memory_order_seq_cst);
      std::atomic_thread_fence(std::memory_order_seq_cst);
      const std::uint64_t seen = epoch.load(std::memory_order_seq_cst);
      if (!stop && !any_work()) {
        worker_cv.wait(lk, [&] { return stop || epoch.load(std::memory_order_seq_cst) != seen; });
      }
      worker_sleepers.fetch_sub(1, std::memory_order_seq_cst);
      if (stop) return;
      idle = 0;
    }
  }

  void pinned_main() {
    for (;;) {
      std::uint32_t index;
      {
        std::unique_lock lk(pinned_mutex);
        pinned_cv.wait(lk, [&] { return pinned_stop || !pinned_queue.empty(); });
        if (pinned_queue.empty()) return;  // stop requested and nothing left
        index = pinned_queue.front();
        pinned_queue.pop_front();
      }
      execute(index);
    }
  }

  // Helps until done() holds; sleeps (woken by any finish or new work) once nothing is runnable.
  template <class Done>
  void help_until(Done&& done) {
    unsigned idle = 0;
    while (!done()) {
      if (try_run_one()) {
        idle = 0;
        continue;
      }
      if (host || ++idle < kSpinsBeforeSleep) {
        std::this_thread::yield();
        continue;
      }
      std::unique_lock lk(sleep_mutex);
      waiter_sleepers.fetch_add(1, std::memory_order_seq_cst);
      std::atomic_thread_fence(std::memory_order_seq_cst);
      const std::uint64_t seen = epoch.load(std::memory_order_seq_cst);
      if (!done() && !any_work()) {
        waiter_cv.wait(lk, [&] { return epoch.load(std::memory_order_seq_cst) != seen; });
      }
      waiter_sleepers.fetch_sub(1, std::memory_order_seq_cst);
      idle = 0;
    }
  }

  JobHandle submit(std::function<void()> fn, std::span<const JobHandle> deps, bool pinned) {
    BRUME_ASSERT(fn != nullptr, "submit: empty function");
    const std::uint32_t index = allocate();
    Job& j = job(index);
    j.fn = std::move(fn);
    j.pinned = pinned;
    j.finished.store(false, std::memory_order_relaxed);
    j.pending.store(1, std::memory_order_relaxed);  // held by this function until deps are linked
    const std::uint32_t generation = j.generation.load(std::memory_order_relaxed);
    states[self_queue()].submitted.fetch_add(1, std::memory_order_acq_rel);
    for (const JobHandle& d : deps) {
      if (!d.valid()) continue;
      Job* dj = find(d.index);
      BRUME_ASSERT(dj != nullptr, "submit: dependency handle was never issued by this JobSystem");
      std::exception_ptr inherited;
      {
        std::lock_guard lk(dj->lock);
        if (dj->generation.load(std::memory_order_relaxed) != d.generation) continue;  // done
        if (!dj->finished.load(std::memory_order_relaxed)) {
          dj->successors.push_back(index);
          j.pending.fetch_add(1, std::memory_order_relaxed);
        } else {
          inherited = dj->error;
        }
      }
      if (inherited) {
        std::lock_guard lk(j.lock);
        if (!j.error) j.error = inherited;
      }
    }
    if (j.pending.fetch_sub(1, std::memory_order_acq_rel) == 1) make_ready(index);
    return JobHandle{index, generation};
  }

  void wait(JobHandle h) {
    if (!h.valid()) return;
    Job* j = find(h.index);
    BRUME_ASSERT(j != nullptr, "wait: handle was never issued by this JobSystem");
    help_until([&] {
      return j->generation.load(std::memory_order_acquire) != h.generation ||
             j->finished.load(std::memory_order_acquire);
    });
    std::exception_ptr error;
    {
      std::lock_guard lk(j->lock);
      // Taking the exception under the lock makes exactly one waiter its owner (and releaser).
      if (j->generation.load(std::memory_order_relaxed) == h.generation)
        error = std::exchange(j->error, nullptr);
    }
    if (error) {
      release(h.index);
      std::rethrow_exception(error);
    }
  }

  void start() {
    owner = std::this_thread::get_id();
    states = std::vector<ThreadState>(1 + workers);
    if (host) return;
    queues = std::vector<WorkQueue>(1 + workers);
    threads.reserve(workers);
    for (std::uint32_t w = 0; w < workers; ++w) threads.emplace_back([this, w] { worker_main(w); });
    if (has_pinned_thread) {
      pinned_thread = std::thread([this] { pinned_main(); });
      pinned_id = pinned_thread.get_id();
    }
  }

  void shutdown() {
    help_until([&] { return live() == 0; });
    {
      std::lock_guard lk(sleep_mutex);
      stop = true;
    }
    worker_cv.notify_all();
    for (auto& t : threads) t.join();
    if (pinned_thread.joinable()) {
      {
        std::lock_guard lk(pinned_mutex);
        pinned_stop = true;
      }
      pinned_cv.notify_all();
      pinned_thread.join();
    }
    std::uint32_t uncollected = 0;
    for (std::uint32_t i = 0; i < slot_count; ++i)
      if (job(i).error) ++uncollected;
    if (uncollected > 0)
      BRUME_LOG_ERROR("JobSystem: {} failed job(s) were never waited on; their exceptions are lost",
                      uncollected);
    for (auto& c : chunks) delete[] c.load(std::memory_order_relaxed);
  }
};

thread_local JobSystem::Impl* JobSystem::Impl::tl_system = nullptr;
thread_local std::uint32_t JobSystem::Impl::tl_queue = 0;

JobSystem::JobSystem(const JobSystemDesc& desc) : impl_(std::make_unique<Impl>()) {
  impl_->workers = desc.worker_threads;
  impl_->serial = desc.worker_threads == 0;
  impl_->has_pinned_thread = desc.pinned_thread;
  impl_->start();
}

JobSystem::JobSystem(HostScheduler& host) : impl_(std::make_unique<Impl>()) {
  impl_->host = &host;
  impl_->start();
}

JobSystem::~JobSystem() { impl_->shutdown(); }

std::uint32_t JobSystem::thread_count() const {
  if (impl_->host) return std::max(1u, impl_->host->thread_count());
  return impl_->workers + 1;
}

bool JobSystem::serial() const { return impl_->serial && !impl_->host; }

void JobSystem::parallel_for(std::uint32_t count, std::uint32_t grain,
                             const std::function<void(std::uint32_t, std::uint32_t)>& fn) {
  BRUME_ASSERT(grain > 0, "parallel_for: grain must be at least 1");
  if (count == 0) return;
  const std::uint32_t chunks = count / grain + (count % grain != 0 ? 1u : 0u);
  auto run_chunk = [&](std::uint32_t c) {
    const std::uint32_t begin = c * grain;
    fn(begin, std::min(count, begin + std::min(grain, count - begin)));
  };
  if (serial() || chunks == 1) {
    for (std::uint32_t c = 0; c < chunks; ++c) run_chunk(c);
    return;
  }
  // Chunks are claimed from a shared counter: which thread runs chunk c varies, its bounds never.
  std::atomic<std::uint32_t> next{0};
  std::atomic<std::uint32_t> running_helpers{0};
  std::mutex error_mutex;
  std::exception_ptr first_error;
  auto drain = [&] {
    for (std::uint32_t c; (c = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      try {
        run_chunk(c);
      } catch (...) {
        std::lock_guard lk(error_mutex);
        if (!first_error) first_error = std::current_exception();
        next.store(chunks, std::memory_order_relaxed);  // the remaining chunks are skipped
      }
    }
  };
  const std::uint32_t helpers = std::min(thread_count() - 1, chunks - 1);
  running_helpers.store(helpers, std::memory_order_relaxed);
  for (std::uint32_t h = 0; h < helpers; ++h) {
    impl_->submit(
        [&] {
          drain();
          running_helpers.fetch_sub(1, std::memory_order_acq_rel);
        },
        {}, false);
  }
  drain();
  // Helpers reference this frame: wait for every one, even those that found nothing left.
  impl_->help_until([&] { return running_helpers.load(std::memory_order_acquire) == 0; });
  if (first_error) std::rethrow_exception(first_error);
}

JobHandle JobSystem::submit(std::function<void()> fn, std::span<const JobHandle> deps) {
  return impl_->submit(std::move(fn), deps, false);
}

JobHandle JobSystem::submit_pinned(std::function<void()> fn, std::span<const JobHandle> deps) {
  return impl_->submit(std::move(fn), deps, true);
}

void JobSystem::wait(JobHandle handle) { impl_->wait(handle); }

}  // namespace brume::jobs

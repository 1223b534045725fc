// Tests of JobSystem over a HostScheduler: a host engine's own threads run Brume's job graph.
#include <catch2/catch.hpp>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "brume/jobs/host_scheduler.hpp"
#include "brume/jobs/job_system.hpp"

namespace {

// A deliberately plain host: one FIFO shared by N threads, plus a pinned FIFO its own thread drains.
class ToyHost final : public brume::jobs::HostScheduler {
 public:
  explicit ToyHost(std::uint32_t n) {
    for (std::uint32_t i = 0; i < n; ++i) threads_.emplace_back([this] { loop(queue_); });
    pinned_thread_ = std::thread([this] { loop(pinned_); });
  }
  ~ToyHost() override {
    {
      std::lock_guard lk(m_);
      stop_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
    pinned_thread_.join();
  }
  std::uint32_t thread_count() const override { return static_cast<std::uint32_t>(threads_.size()); }
  void schedule(std::function<void()> task) override { push(queue_, std::move(task)); }
  void schedule_pinned(std::function<void()> task) override { push(pinned_, std::move(task)); }
  bool help_one() override {
    std::function<void()> task;
    {
      std::lock_guard lk(m_);
      if (queue_.empty()) return false;
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    task();
    return true;
  }
  std::set<std::thread::id> worker_ids() const {
    std::set<std::thread::id> s;
    for (auto& t : threads_) s.insert(t.get_id());
    return s;
  }
  std::thread::id pinned_id() const { return pinned_thread_.get_id(); }
  std::atomic<int> scheduled{0};

 private:
  void push(std::deque<std::function<void()>>& q, std::function<void()> task) {
    scheduled.fetch_add(1);
    {
      std::lock_guard lk(m_);
      q.push_back(std::move(task));
    }
    cv_.notify_all();
  }
  void loop(std::deque<std::function<void()>>& q) {
    for (;;) {
      std::function<void()> task;
      {
        std::unique_lock lk(m_);
        cv_.wait(lk, [&] { return stop_ || !q.empty(); });
        if (q.empty()) return;
        task = std::move(q.front());
        q.pop_front();
      }
      task();
    }
  }
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> queue_, pinned_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
  std::thread pinned_thread_;
};

}  // namespace

TEST_CASE("a host scheduler runs the job graph with dependencies and pinning", "[null]") {
  ToyHost host(3);
  std::mutex m;
  std::set<std::thread::id> plain_ids, pinned_ids;
  std::vector<int> order;
  {
    brume::jobs::JobSystem js(host);
    REQUIRE(js.thread_count() == 3);
    REQUIRE_FALSE(js.serial());
    auto a = js.submit([&] {
      std::lock_guard lk(m);
      order.push_back(1);
      plain_ids.insert(std::this_thread::get_id());
    });
    auto b = js.submit_pinned(
        [&] {
          std::lock_guard lk(m);
          order.push_back(2);
          pinned_ids.insert(std::this_thread::get_id());
        },
        std::vector<brume::jobs::JobHandle>{a});
    auto c = js.submit([] { throw std::runtime_error("host job failed"); },
                       std::vector<brume::jobs::JobHandle>{b});
    REQUIRE_THROWS_WITH(js.wait(c), "host job failed");
    std::atomic<int> n{0};
    js.parallel_for(100, 10, [&](std::uint32_t bb, std::uint32_t e) { n.fetch_add(int(e - bb)); });
    REQUIRE(n.load() == 100);
  }
  REQUIRE(order == std::vector<int>{1, 2});  // b depends on a
  REQUIRE(pinned_ids == std::set<std::thread::id>{host.pinned_id()});
  // Plain jobs run on host workers, or on this thread when wait() helped through help_one().
  for (auto id : plain_ids)
    REQUIRE((host.worker_ids().count(id) == 1 || id == std::this_thread::get_id()));
  REQUIRE(host.scheduled.load() >= 3);  // every job went through the host
}

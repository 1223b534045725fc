// ToyHost: a deliberately plain host engine scheduler for tests (one FIFO shared by N threads,
// plus a pinned FIFO that its own thread drains).
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "brume/jobs/host_scheduler.hpp"

namespace brume::test {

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


}  // namespace brume::test

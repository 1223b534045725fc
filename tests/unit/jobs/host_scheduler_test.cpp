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
#include "toy_host.hpp"
#include "brume/jobs/job_system.hpp"

using brume::test::ToyHost;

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

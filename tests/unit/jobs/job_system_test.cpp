// Tests of JobSystem: chunk coverage, bit-identical results for 1/2/8 threads, ordering, errors, pinning.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "brume/test/abort_check.hpp"
#include "brume/base/log.hpp"
#include "brume/jobs/job_system.hpp"

using brume::jobs::JobHandle;
using brume::jobs::JobSystem;
using brume::jobs::JobSystemDesc;

namespace {

// A float reduction whose result depends on summation order: any thread-count dependence in how
// the range is split would change the low bits.
double chunked_sum(JobSystem& js, const std::vector<float>& data, std::uint32_t grain) {
  const auto n = static_cast<std::uint32_t>(data.size());
  const std::uint32_t chunks = (n + grain - 1) / grain;
  std::vector<float> partial(chunks, 0.0f);
  js.parallel_for(n, grain, [&](std::uint32_t b, std::uint32_t e) {
    float s = 0.0f;
    for (std::uint32_t i = b; i < e; ++i) s += std::sin(data[i]) * data[i];
    partial[b / grain] = s;
  });
  double total = 0.0;
  for (float p : partial) total += p;  // combined in chunk order, never completion order
  return total;
}

}  // namespace

TEST_CASE("parallel_for calls every index exactly once in grain-aligned chunks", "[null]") {
  // Fact checked: the chunks partition [0, count): each starts at a multiple of grain and ends at
  // min(begin + grain, count), whatever the thread count.
  for (std::uint32_t workers : {0u, 1u, 7u}) {
    JobSystem js(JobSystemDesc{.worker_threads = workers});
    for (std::uint32_t count : {0u, 1u, 5u, 64u, 1000u, 4097u}) {
      for (std::uint32_t grain : {1u, 3u, 64u, 5000u}) {
        std::vector<std::atomic<int>> hits(count);
        std::atomic<bool> bad_bounds{false};
        js.parallel_for(count, grain, [&](std::uint32_t b, std::uint32_t e) {
          if (b % grain != 0 || e != std::min(count, b + grain) || b >= e) bad_bounds = true;
          for (std::uint32_t i = b; i < e; ++i) hits[i].fetch_add(1);
        });
        CHECK_FALSE(bad_bounds.load());
        for (std::uint32_t i = 0; i < count; ++i) REQUIRE(hits[i].load() == 1);
      }
    }
  }
}

TEST_CASE("parallel_for results are bit-identical for 1, 2 and 8 threads", "[null]") {
  std::vector<float> data(100000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<float>(i % 1013) * 0.37f;
  JobSystem serial(JobSystemDesc{.worker_threads = 0});
  const double reference = chunked_sum(serial, data, 997);
  for (std::uint32_t threads : {1u, 2u, 8u}) {
    JobSystem js(JobSystemDesc{.worker_threads = threads - 1});
    REQUIRE(js.thread_count() == threads);
    for (int run = 0; run < 5; ++run) {
      const double got = chunked_sum(js, data, 997);
      // Exact equality of the bit pattern: the partition is by index, so no tolerance applies.
      REQUIRE(std::memcmp(&got, &reference, sizeof got) == 0);
    }
  }
}

TEST_CASE("a job never starts before its dependencies finish", "[null]") {
  // Instrumentation, not timing: every job stamps a global sequence number at start and end;
  // for each edge d -> j, end(d) < start(j) must hold in that total order.
  JobSystem js(JobSystemDesc{.worker_threads = 7});
  for (int round = 0; round < 50; ++round) {
    constexpr int kLayers = 6, kWidth = 8;
    std::atomic<int> clock{0};
    std::vector<int> start(kLayers * kWidth), end(kLayers * kWidth);
    std::vector<JobHandle> handles(kLayers * kWidth);
    std::vector<std::vector<int>> deps_of(kLayers * kWidth);
    for (int l = 0; l < kLayers; ++l) {
      for (int w = 0; w < kWidth; ++w) {
        const int id = l * kWidth + w;
        std::vector<JobHandle> deps;
        if (l > 0) {
          for (int k : {w, (w + 3) % kWidth}) {  // two parents in the previous layer
            deps_of[id].push_back((l - 1) * kWidth + k);
            deps.push_back(handles[(l - 1) * kWidth + k]);
          }
        }
        handles[id] = js.submit(
            [&, id] {
              start[id] = clock.fetch_add(1);
              volatile double x = 0;
              for (int i = 0; i < 200 * (id % 5); ++i) x = x + std::sqrt(double(i));
              end[id] = clock.fetch_add(1);
            },
            deps);
      }
    }
    for (auto h : handles) js.wait(h);
    for (int id = 0; id < kLayers * kWidth; ++id)
      for (int d : deps_of[id]) REQUIRE(end[d] < start[id]);
  }
}

TEST_CASE("serial mode runs jobs on the calling thread in submission order", "[null]") {
  JobSystem js(JobSystemDesc{.worker_threads = 0});
  REQUIRE(js.serial());
  REQUIRE(js.thread_count() == 1);
  std::vector<int> order;
  std::set<std::thread::id> ids;
  std::vector<JobHandle> hs;
  for (int i = 0; i < 10; ++i) {
    hs.push_back(js.submit([&, i] {
      order.push_back(i);
      ids.insert(std::this_thread::get_id());
    }));
  }
  hs.push_back(js.submit_pinned([&] { order.push_back(10); }));
  for (auto h : hs) js.wait(h);
  REQUIRE(order == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  REQUIRE(ids == std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST_CASE("an exception thrown by a job is re-thrown by wait", "[null]") {
  for (std::uint32_t workers : {0u, 2u}) {
    JobSystem js(JobSystemDesc{.worker_threads = workers});
    auto h = js.submit([] { throw std::runtime_error("boom"); });
    REQUIRE_THROWS_WITH(js.wait(h), "boom");
    // The exception has one owner: a second wait on the now-recycled handle returns normally.
    REQUIRE_NOTHROW(js.wait(h));
  }
}

TEST_CASE("dependents of a failed job do not run and carry its exception", "[null]") {
  for (std::uint32_t workers : {0u, 3u}) {
    JobSystem js(JobSystemDesc{.worker_threads = workers});
    std::atomic<bool> ran{false};
    auto a = js.submit([] { throw std::logic_error("first failure"); });
    auto b = js.submit([&] { ran = true; }, std::vector<JobHandle>{a});
    auto c = js.submit([&] { ran = true; }, std::vector<JobHandle>{b});
    REQUIRE_THROWS_WITH(js.wait(c), "first failure");
    REQUIRE_THROWS_WITH(js.wait(a), "first failure");
    REQUIRE_THROWS_WITH(js.wait(b), "first failure");
    REQUIRE_FALSE(ran.load());
  }
}

TEST_CASE("parallel_for re-throws the exception of a chunk", "[null]") {
  for (std::uint32_t workers : {0u, 1u, 7u}) {
    JobSystem js(JobSystemDesc{.worker_threads = workers});
    REQUIRE_THROWS_WITH(js.parallel_for(1000, 10,
                                        [](std::uint32_t b, std::uint32_t) {
                                          if (b == 500) throw std::runtime_error("chunk 50");
                                        }),
                        "chunk 50");
    // The pool is still usable afterwards.
    std::atomic<int> n{0};
    js.parallel_for(100, 1, [&](std::uint32_t, std::uint32_t) { n.fetch_add(1); });
    REQUIRE(n.load() == 100);
  }
}

TEST_CASE("waiting on a finished job's stale handle returns at once", "[null]") {
  JobSystem js(JobSystemDesc{.worker_threads = 1});
  int x = 0;
  auto h = js.submit([&] { x = 1; });
  js.wait(h);
  REQUIRE(x == 1);
  // Reuse the slot many times; the old handle's generation no longer matches any live job.
  for (int i = 0; i < 10000; ++i) js.wait(js.submit([] {}));
  js.wait(h);
  js.wait(JobHandle{});  // the default handle names no job
  // A dependency on a finished job is already satisfied.
  bool ran = false;
  js.wait(js.submit([&] { ran = true; }, std::vector<JobHandle>{h}));
  REQUIRE(ran);
}

TEST_CASE("wait helps: the waiting thread runs queued jobs itself", "[null]") {
  // One worker is held inside job A until job B has run. B can only run on the waiting caller,
  // so if wait() did not help, A would hit its 10 s escape hatch and report it.
  JobSystem js(JobSystemDesc{.worker_threads = 1});
  std::atomic<bool> a_started{false}, b_done{false}, a_timed_out{false};
  auto a = js.submit([&] {
    a_started = true;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!b_done.load()) {
      if (std::chrono::steady_clock::now() > until) {
        a_timed_out = true;
        return;
      }
      std::this_thread::yield();
    }
  });
  while (!a_started.load()) std::this_thread::yield();
  std::thread::id b_thread;
  auto b = js.submit([&] {
    b_thread = std::this_thread::get_id();
    b_done = true;
  });
  js.wait(b);
  js.wait(a);
  REQUIRE_FALSE(a_timed_out.load());
  REQUIRE(b_thread == std::this_thread::get_id());
}

TEST_CASE("pinned jobs run on the one pinned thread", "[null]") {
  SECTION("dedicated pinned thread") {
    JobSystem js(JobSystemDesc{.worker_threads = 2, .pinned_thread = true});
    std::mutex m;
    std::set<std::thread::id> pinned_ids;
    std::vector<JobHandle> hs;
    for (int i = 0; i < 50; ++i) {
      auto plain = js.submit([] {});
      hs.push_back(js.submit_pinned(
          [&] {
            std::lock_guard lk(m);
            pinned_ids.insert(std::this_thread::get_id());
          },
          std::vector<JobHandle>{plain}));
    }
    for (auto h : hs) js.wait(h);
    REQUIRE(pinned_ids.size() == 1);
    REQUIRE(*pinned_ids.begin() != std::this_thread::get_id());
  }
  SECTION("no pinned thread: the owner thread runs pinned jobs while it waits") {
    JobSystem js(JobSystemDesc{.worker_threads = 2});
    std::thread::id ran_on;
    auto work = js.submit([] {});
    auto p = js.submit_pinned([&] { ran_on = std::this_thread::get_id(); },
                              std::vector<JobHandle>{work});
    js.wait(p);
    REQUIRE(ran_on == std::this_thread::get_id());
  }
  SECTION("serial mode with a pinned thread uses it and keeps submission order") {
    JobSystem js(JobSystemDesc{.worker_threads = 0, .pinned_thread = true});
    std::vector<std::pair<char, std::thread::id>> log;  // only one thread runs at a time here
    auto rec = [&](char c) { return [&log, c] { log.emplace_back(c, std::this_thread::get_id()); }; };
    auto a = js.submit(rec('a'));
    auto p = js.submit_pinned(rec('p'), std::vector<JobHandle>{a});
    auto b = js.submit(rec('b'), std::vector<JobHandle>{p});
    auto c = js.submit(rec('c'));
    for (auto h : {a, p, b, c}) js.wait(h);
    REQUIRE(log.size() == 4);
    const auto me = std::this_thread::get_id();
    CHECK((log[0].first == 'a' && log[1].first == 'p' && log[2].first == 'b' && log[3].first == 'c'));
    CHECK(log[0].second == me);
    CHECK(log[1].second != me);  // the pinned thread
    CHECK(log[2].second == me);  // b became ready when p finished, yet runs on the caller
    CHECK(log[3].second == me);
  }
}

TEST_CASE("parallel_for nested inside jobs completes", "[null]") {
  // Every worker blocks in an inner parallel_for; progress relies on waiting threads helping.
  JobSystem js(JobSystemDesc{.worker_threads = 3});
  std::atomic<std::uint64_t> sum{0};
  std::vector<JobHandle> hs;
  for (int j = 0; j < 16; ++j) {
    hs.push_back(js.submit([&] {
      js.parallel_for(1000, 7, [&](std::uint32_t b, std::uint32_t e) {
        std::uint64_t s = 0;
        for (std::uint32_t i = b; i < e; ++i) s += i;
        sum.fetch_add(s);
      });
    }));
  }
  for (auto h : hs) js.wait(h);
  REQUIRE(sum.load() == 16ull * (999ull * 1000ull / 2));  // 16 × the closed form of 0 + ... + 999
}

TEST_CASE("the destructor runs every outstanding job", "[null]") {
  std::atomic<int> n{0};
  {
    JobSystem js(JobSystemDesc{.worker_threads = 2});
    JobHandle prev;
    for (int i = 0; i < 1000; ++i) prev = js.submit([&] { n.fetch_add(1); }, std::vector<JobHandle>{prev});
  }
  REQUIRE(n.load() == 1000);
}

TEST_CASE("misuse of the job system aborts with a message naming the mistake", "[null]") {
  CHECK(brume::test::aborts_with(
      [] {
        JobSystem js(JobSystemDesc{.worker_threads = 0});
        js.parallel_for(10, 0, [](std::uint32_t, std::uint32_t) {});
      },
      "grain must be at least 1"));
  CHECK(brume::test::aborts_with(
      [] {
        JobSystem js(JobSystemDesc{.worker_threads = 0});
        js.wait(JobHandle{123456, 1});
      },
      "never issued by this JobSystem"));
  CHECK(brume::test::aborts_with(
      [] {
        JobSystem js(JobSystemDesc{.worker_threads = 0});
        js.submit(std::function<void()>{});
      },
      "empty function"));
}

TEST_CASE("an exception nobody waited for is logged when the job system is destroyed", "[null]") {
  std::vector<std::string> lines;
  auto previous = brume::set_log_sink([&](brume::LogLevel, std::string_view m) { lines.emplace_back(m); });
  {
    JobSystem js(JobSystemDesc{.worker_threads = 1});
    js.submit([] { throw std::runtime_error("ignored"); });
  }
  brume::set_log_sink(previous);
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0], Catch::Contains("1 failed job(s) were never waited on"));
}

TEST_CASE("random job graphs respect every edge on 8 threads (stress)", "[null][slow]") {
  // Seeded random DAGs (each job depends on up to 4 earlier ones); the same stamp-based check as
  // above, over many graphs, plus: every job ran exactly once.
  JobSystem js(JobSystemDesc{.worker_threads = 7});
  std::uint64_t seed = 12345;
  auto next = [&] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;  // LCG: reproducible
    return static_cast<std::uint32_t>(seed >> 33);
  };
  for (int graph = 0; graph < 40; ++graph) {
    constexpr int kJobs = 2000;
    std::atomic<int> clock{0};
    std::vector<int> start(kJobs, -1), end(kJobs, -1);
    std::vector<std::atomic<int>> runs(kJobs);
    std::vector<JobHandle> hs(kJobs);
    std::vector<std::vector<int>> deps(kJobs);
    for (int i = 0; i < kJobs; ++i) {
      std::vector<JobHandle> dh;
      const int nd = i == 0 ? 0 : int(next() % 5);
      for (int d = 0; d < nd; ++d) {
        const int j = int(next() % std::uint32_t(i));
        deps[i].push_back(j);
        dh.push_back(hs[j]);
      }
      hs[i] = js.submit(
          [&, i] {
            start[i] = clock.fetch_add(1);
            runs[i].fetch_add(1);
            end[i] = clock.fetch_add(1);
          },
          dh);
    }
    for (auto h : hs) js.wait(h);
    for (int i = 0; i < kJobs; ++i) {
      REQUIRE(runs[i].load() == 1);
      for (int j : deps[i]) REQUIRE(end[j] < start[i]);
    }
  }
}

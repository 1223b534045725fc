// Tests of Scheduler: the graph derived from declared sets, no reader/writer overlap, parallel readers, errors.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "brume/ecs/scheduler.hpp"

using brume::ecs::Reads;
using brume::ecs::Registry;
using brume::ecs::Scheduler;
using brume::ecs::SchedulerError;
using brume::ecs::SystemDesc;
using brume::ecs::Writes;
using brume::jobs::JobSystem;
using brume::jobs::JobSystemDesc;

namespace {
struct Pos {
  float x = 0;
};
struct Vel {
  float x = 0;
};
struct Mass {
  float m = 1;
};

// Records each system's [start, end] on one global atomic clock: a total order of events.
struct Trace {
  std::atomic<int> clock{0};
  std::vector<std::pair<int, int>> spans;
  explicit Trace(std::size_t n) : spans(n) {}
  template <class Fn>
  std::function<void(Registry&)> wrap(std::size_t i, Fn fn) {
    return [this, i, fn](Registry& r) {
      spans[i].first = clock.fetch_add(1);
      fn(r);
      spans[i].second = clock.fetch_add(1);
    };
  }
};
}  // namespace

TEST_CASE("the graph links exactly the conflicting earlier systems", "[null]") {
  Scheduler s;
  auto nop = [](Registry&) {};
  REQUIRE(s.add("read_pos_a", Reads<Pos>{}, Writes<>{}, nop).ok());      // 0
  REQUIRE(s.add("read_pos_b", Reads<Pos, Mass>{}, Writes<>{}, nop).ok());  // 1
  REQUIRE(s.add("write_pos", Reads<Vel>{}, Writes<Pos>{}, nop).ok());   // 2: after both readers
  REQUIRE(s.add("write_vel", Reads<>{}, Writes<Vel>{}, nop).ok());      // 3: after 2 (2 reads Vel)
  REQUIRE(s.add("read_mass", Reads<Mass>{}, Writes<>{}, nop).ok());     // 4: no conflict at all
  REQUIRE(s.add("read_pos_c", Reads<Pos>{}, Writes<>{}, nop).ok());     // 5: after the writer 2
  // Expected edges derived by hand from the rule in scheduler.hpp.
  CHECK(s.dependencies(0).empty());
  CHECK(s.dependencies(1).empty());
  CHECK(s.dependencies(2) == std::vector<std::uint32_t>{0, 1});
  CHECK(s.dependencies(3) == std::vector<std::uint32_t>{2});
  CHECK(s.dependencies(4).empty());
  CHECK(s.dependencies(5) == std::vector<std::uint32_t>{2});
  CHECK(s.to_dot().find("s2 -> s5") != std::string::npos);
}

TEST_CASE("a writer never overlaps a reader or writer of its types", "[null]") {
  // Instrumentation: for every pair with a declared conflict, one span ends before the other
  // starts in the global event order. Repeated with 8 threads to give overlaps every chance.
  JobSystem js(JobSystemDesc{.worker_threads = 7});
  Registry r;
  for (int i = 0; i < 1000; ++i) {
    auto e = r.create();
    r.emplace<Pos>(e);
    r.emplace<Vel>(e, 1.0f);
  }
  for (int round = 0; round < 30; ++round) {
    Scheduler s;
    Trace t(6);
    auto busy = [](Registry& reg) {
      float acc = 0;
      reg.view<const Pos, const Vel>().each([&](const Pos& p, const Vel& v) { acc += p.x + v.x; });
      volatile float sink = acc;
      (void)sink;
    };
    REQUIRE(s.add("r1", Reads<Pos>{}, Writes<>{}, t.wrap(0, busy)).ok());
    REQUIRE(s.add("r2", Reads<Pos, Vel>{}, Writes<>{}, t.wrap(1, busy)).ok());
    REQUIRE(s.add("w_pos", Reads<Vel>{}, Writes<Pos>{}, t.wrap(2, [](Registry& reg) {
                    reg.view<Pos, const Vel>().each([](Pos& p, const Vel& v) { p.x += v.x; });
                  })).ok());
    REQUIRE(s.add("r3", Reads<Pos>{}, Writes<>{}, t.wrap(3, busy)).ok());
    REQUIRE(s.add("w_vel", Reads<>{}, Writes<Vel>{}, t.wrap(4, busy)).ok());
    REQUIRE(s.add("r4", Reads<Vel>{}, Writes<>{}, t.wrap(5, busy)).ok());
    s.run(r, js);
    for (std::uint32_t i = 0; i < s.size(); ++i)
      for (std::uint32_t d : s.dependencies(i)) REQUIRE(t.spans[d].second < t.spans[i].first);
  }
  // The writer ran 30 times: each Pos.x advanced by Vel.x = 1 each round.
  r.view<const Pos>().each([](const Pos& p) { REQUIRE(p.x == 30.0f); });
}

TEST_CASE("readers of the same types may run at the same time", "[null]") {
  // Two readers rendezvous: each signals it started, then waits (up to 10 s) for the other. They
  // can only both see the other if the scheduler let them overlap (no edge between readers).
  JobSystem js(JobSystemDesc{.worker_threads = 1});
  Registry r;
  Scheduler s;
  std::atomic<int> started{0};
  std::atomic<int> met{0};
  auto reader = [&](Registry&) {
    started.fetch_add(1);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (started.load() < 2 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    if (started.load() == 2) met.fetch_add(1);
  };
  REQUIRE(s.add("reader_a", Reads<Pos>{}, Writes<>{}, reader).ok());
  REQUIRE(s.add("reader_b", Reads<Pos>{}, Writes<>{}, reader).ok());
  REQUIRE(s.dependencies(1).empty());
  s.run(r, js);
  REQUIRE(met.load() == 2);
}

TEST_CASE("scheduled simulation results are bit-identical for 1, 2 and 8 threads", "[null]") {
  // Determinism: the graph fixes the order of every conflicting pair, so the final values are
  // the same for 1, 2 and 8 threads (floating-point sums included: no pair races).
  auto simulate = [](std::uint32_t threads) {
    JobSystem js(JobSystemDesc{.worker_threads = threads - 1});
    Registry r;
    for (int i = 0; i < 500; ++i) {
      auto e = r.create();
      r.emplace<Pos>(e, float(i) * 0.1f);
      r.emplace<Vel>(e, 0.3f);
      r.emplace<Mass>(e, 1.0f + float(i % 7));
    }
    Scheduler s;
    REQUIRE(s.add("gravity", Reads<Mass>{}, Writes<Vel>{}, [](Registry& reg) {
                reg.view<Vel, const Mass>().each([](Vel& v, const Mass& m) { v.x -= 0.01f * m.m; });
              }).ok());
    REQUIRE(s.add("integrate", Reads<Vel>{}, Writes<Pos>{}, [](Registry& reg) {
                reg.view<Pos, const Vel>().each([](Pos& p, const Vel& v) { p.x += v.x * 0.016f; });
              }).ok());
    REQUIRE(s.add("drag", Reads<>{}, Writes<Vel>{}, [](Registry& reg) {
                reg.view<Vel>().each([](Vel& v) { v.x *= 0.99f; });
              }).ok());
    for (int step = 0; step < 20; ++step) s.run(r, js);
    std::vector<float> out;
    r.view<const Pos>().each([&](const Pos& p) { out.push_back(p.x); });
    return out;
  };
  const auto one = simulate(1);
  REQUIRE(simulate(2) == one);  // exact equality: identical operation order per value
  REQUIRE(simulate(8) == one);
}

TEST_CASE("an exception in a system is re-thrown by run and dependents are skipped", "[null]") {
  JobSystem js(JobSystemDesc{.worker_threads = 2});
  Registry r;
  Scheduler s;
  bool dependent_ran = false;
  REQUIRE(s.add("fails", Reads<>{}, Writes<Pos>{}, [](Registry&) { throw std::runtime_error("system fails"); }).ok());
  REQUIRE(s.add("after", Reads<Pos>{}, Writes<>{}, [&](Registry&) { dependent_ran = true; }).ok());
  REQUIRE_THROWS_WITH(s.run(r, js), "system fails");
  REQUIRE_FALSE(dependent_ran);
}

TEST_CASE("every add_system validation error is reported with its code and the system name", "[null]") {
  Scheduler s;
  auto nop = [](Registry&) {};
  REQUIRE(s.add("ok", Reads<Pos>{}, Writes<Vel>{}, nop).ok());
  auto expect = [&](brume::Status st, SchedulerError code, const char* text) {
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().code == static_cast<int>(code));
    CHECK_THAT(st.error().message, Catch::Contains(text));
  };
  expect(s.add("", Reads<>{}, Writes<>{}, nop), SchedulerError::kEmptyName, "name is empty");
  expect(s.add("ok", Reads<>{}, Writes<>{}, nop), SchedulerError::kDuplicateName, "'ok' already exists");
  expect(s.add("nofn", Reads<>{}, Writes<>{}, nullptr), SchedulerError::kMissingFunction, "'nofn'");
  expect(s.add("both", Reads<Pos>{}, Writes<Pos>{}, nop), SchedulerError::kReadAndWrite, "both reads and writes");
  expect(s.add("dup", Reads<Pos, Pos>{}, Writes<>{}, nop), SchedulerError::kDuplicateType, "listed twice");
  expect(s.add("dupw", Reads<>{}, Writes<Vel, Vel>{}, nop), SchedulerError::kDuplicateType, "'dupw'");
  REQUIRE(s.size() == 1);  // nothing half-added
}

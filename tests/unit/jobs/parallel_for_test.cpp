// jobs::ParallelFor: every index in exactly one chunk, the chunks fixed by count and grain alone
// (the same serially and on 1 or 3 workers), and a host's own scheduler called in its place.
#include <catch2/catch.hpp>
#include <algorithm>
#include <atomic>
#include <mutex>
#include <utility>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"

using brume::jobs::JobSystem;
using brume::jobs::ParallelFor;

namespace {

std::vector<std::pair<std::uint32_t, std::uint32_t>> chunks_of(const ParallelFor& pf, std::uint32_t count,
                                                               std::uint32_t grain) {
  std::mutex m;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> chunks;
  pf(count, grain, [&](std::uint32_t b, std::uint32_t e) {
    std::lock_guard lock(m);
    chunks.emplace_back(b, e);
  });
  std::sort(chunks.begin(), chunks.end());
  return chunks;
}

}  // namespace

TEST_CASE("ParallelFor covers [0, count) once in grain-sized chunks, with or without workers", "[null]") {
  JobSystem one({.worker_threads = 1}), three({.worker_threads = 3});
  const ParallelFor serial, on_one(one), on_three(three);
  CHECK_FALSE(static_cast<bool>(serial));
  CHECK(static_cast<bool>(on_one));
  for (const auto& [count, grain] : {std::pair{1000u, 7u}, std::pair{64u, 64u}, std::pair{65u, 64u}, std::pair{1u, 1u},
                                    std::pair{5u, 100u}, std::pair{17u, 1u}}) {
    const auto want = chunks_of(serial, count, grain);
    // The serial chunks are [k g, min((k+1) g, count)): the boundaries depend on count and grain only.
    REQUIRE(want.size() == (count + grain - 1) / grain);
    for (std::size_t k = 0; k < want.size(); ++k) {
      CHECK(want[k].first == k * grain);
      CHECK(want[k].second == std::min<std::uint32_t>(static_cast<std::uint32_t>((k + 1) * grain), count));
    }
    CHECK(chunks_of(on_one, count, grain) == want);
    CHECK(chunks_of(on_three, count, grain) == want);
  }
}

TEST_CASE("ParallelFor edge cases: nothing to do, grain 0, a host scheduler", "[null]") {
  const ParallelFor serial;
  int calls = 0;
  serial(0, 4, [&](std::uint32_t, std::uint32_t) { ++calls; });
  CHECK(calls == 0);
  // grain 0 is read as 1: one call per index.
  CHECK(chunks_of(serial, 3, 0) == std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 1}, {1, 2}, {2, 3}});

  std::atomic<int> scheduled{0};
  const ParallelFor host([&](std::uint32_t count, std::uint32_t grain, const ParallelFor::Body& body) {
    ++scheduled;
    for (std::uint32_t b = 0; b < count; b += grain) body(b, std::min(count, b + grain));
  });
  CHECK(chunks_of(host, 10, 4) == std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 4}, {4, 8}, {8, 10}});
  CHECK(scheduled == 1);
  // A copy uses the same scheduler.
  const ParallelFor copy = host;
  (void)chunks_of(copy, 2, 1);
  CHECK(scheduled == 2);
}

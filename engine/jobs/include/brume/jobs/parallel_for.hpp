// ParallelFor: "run body over [0, count) in chunks of grain" as a value, so a library can be parallel without owning a JobSystem.
//
// A default-constructed ParallelFor runs the body serially on the caller. Chunk boundaries
// depend only on count and grain (JobSystem::parallel_for's rule), so code whose chunks write
// disjoint outputs gives bit-identical results with or without a scheduler.
#pragma once

#include <concepts>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <utility>

namespace brume::jobs {

class JobSystem;

class ParallelFor {
 public:
  using Body = std::function<void(std::uint32_t begin, std::uint32_t end)>;
  using Scheduler = std::function<void(std::uint32_t count, std::uint32_t grain, const Body& body)>;

  ParallelFor() = default;
  // Runs through `jobs`, which must outlive every call.
  explicit ParallelFor(JobSystem& jobs);
  // Any callable with JobSystem::parallel_for's signature (a host engine's own scheduler).
  template <class F>
    requires(!std::same_as<std::remove_cvref_t<F>, ParallelFor> &&
             std::invocable<F&, std::uint32_t, std::uint32_t, const Body&>)
  ParallelFor(F&& scheduler) : scheduler_(std::forward<F>(scheduler)) {}  // NOLINT: implicit on purpose

  // Blocks until body ran over every chunk. grain 0 is treated as 1.
  void operator()(std::uint32_t count, std::uint32_t grain, const Body& body) const;

  // True when a scheduler is attached (false: serial on the caller).
  [[nodiscard]] explicit operator bool() const { return static_cast<bool>(scheduler_); }

 private:
  Scheduler scheduler_;
};

}  // namespace brume::jobs

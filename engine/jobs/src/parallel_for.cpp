// ParallelFor over a JobSystem, and the serial path with the same chunking.
#include "brume/jobs/parallel_for.hpp"

#include <algorithm>

#include "brume/jobs/job_system.hpp"

namespace brume::jobs {

ParallelFor::ParallelFor(JobSystem& jobs)
    : scheduler_([&jobs](std::uint32_t count, std::uint32_t grain, const Body& body) {
        jobs.parallel_for(count, grain, body);
      }) {}

void ParallelFor::operator()(std::uint32_t count, std::uint32_t grain, const Body& body) const {
  if (count == 0) return;
  const std::uint32_t g = std::max<std::uint32_t>(grain, 1);
  if (scheduler_) {
    scheduler_(count, g, body);
    return;
  }
  for (std::uint32_t begin = 0; begin < count;) {
    const std::uint32_t end = begin + std::min(g, count - begin);
    body(begin, end);
    begin = end;
  }
}

}  // namespace brume::jobs

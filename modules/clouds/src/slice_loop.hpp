// for_each_slice: runs body(k) for every z-slice of a lattice, over the job system when one is given.
#pragma once

#include <cstddef>
#include <cstdint>

#include "brume/jobs/job_system.hpp"

namespace brume::clouds::detail {

// Below this many nodes a level is swept on the caller: a job per slice would cost more than the
// slice's arithmetic. Each slice is written by one chunk whatever the path, so results are the same.
inline constexpr std::size_t kParallelMinNodes = 8192;

template <class Body>
void for_each_slice(jobs::JobSystem* jobs, std::uint32_t slices, std::size_t nodes, const Body& body) {
  if (jobs != nullptr && slices > 1 && nodes >= kParallelMinNodes) {
    jobs->parallel_for(slices, 1, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) body(k);
    });
  } else {
    for (std::uint32_t k = 0; k < slices; ++k) body(k);
  }
}

}  // namespace brume::clouds::detail

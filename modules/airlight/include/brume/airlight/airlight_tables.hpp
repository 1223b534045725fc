// All scene-independent airlight tables of one configuration, built at start-up in parallel on the job system.
#pragma once

#include "brume/airlight/airlight_params.hpp"
#include "brume/airlight/h_table.hpp"
#include "brume/airlight/j_table.hpp"

namespace brume::airlight {

// exact_* are empty unless the desc asked for exact mode (then built for desc.exact_g).
struct AirlightTables {
  HTable h_legendre, h_exact;
  JTable j_legendre, j_exact;
};

// Rows of every table run through `pf` (JobSystem::parallel_for's contract); serial when empty.
// Results are bit-identical for any thread count: each texel is computed by one chunk alone.
[[nodiscard]] AirlightTables build_airlight_tables(const AirlightTablesDesc& desc, const ParallelFor& pf = {});

#if defined(BRUME_AIRLIGHT_HAVE_JOBS)
// The ParallelFor of a JobSystem (which must outlive the returned function's use).
[[nodiscard]] ParallelFor job_parallel_for(jobs::JobSystem& js);
#endif

}  // namespace brume::airlight

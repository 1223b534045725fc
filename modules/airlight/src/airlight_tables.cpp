// Builds the H and J tables a configuration needs, through the caller's parallel_for.
#include "brume/airlight/airlight_tables.hpp"

#if defined(BRUME_AIRLIGHT_HAVE_JOBS)
#include "brume/jobs/job_system.hpp"
#endif

namespace brume::airlight {

AirlightTables build_airlight_tables(const AirlightTablesDesc& d, const ParallelFor& pf) {
  AirlightTables t;
  if (d.legendre) {
    t.h_legendre = build_h_table(d.h_size_a, d.h_size_b, false, 0.0, pf);
    t.j_legendre = build_j_table(d.j_size_a, d.j_size_b, d.j_layers, false, 0.0, pf);
  }
  if (d.exact) {
    t.h_exact = build_h_table(d.h_size_a, d.h_size_b, true, d.exact_g, pf);
    t.j_exact = build_j_table(d.j_size_a, d.j_size_b, d.j_layers, true, d.exact_g, pf);
  }
  return t;
}

#if defined(BRUME_AIRLIGHT_HAVE_JOBS)
ParallelFor job_parallel_for(jobs::JobSystem& js) {
  return [&js](std::uint32_t count, std::uint32_t grain, const std::function<void(std::uint32_t, std::uint32_t)>& fn) {
    js.parallel_for(count, grain, fn);
  };
}
#endif

}  // namespace brume::airlight

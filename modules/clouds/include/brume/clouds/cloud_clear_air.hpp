// Clear-air propagation (Max et al. 2004, step 4): light the cloud scatters out of itself and back
// into itself across clear air (into its concavities, between its lumps), as an extra incident
// source for a re-solve.
//
// At every clear-air voxel with a dense face neighbour (a border voxel) a viewing cube
// (cloud_viewing_cube.hpp) records the cloud's radiance arriving there from each bin, without the
// sky (the incident walk already brings the sky, attenuated by the whole cloud, to every voxel).
// A dense voxel's extra incident radiance along bin j is that of the border voxel through which
// its ray back (along -w_j) leaves the dense region, times the transmittance from the voxel's
// centre to it, and it adds, like the sky bins in incident_radiance.hpp,
//   Q0 += a kappa / (4 pi) sum_j L_j W_j T_j,   Q1 += a kappa g / (4 pi) sum_j L_j m_j T_j.
// (A ray from a dense voxel steps through face neighbours, so the first clear voxel it meets is a
// border voxel.) Rays that leave the box from a dense voxel add nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_bake.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"
#include "brume/jobs/parallel_for.hpp"

namespace brume::clouds {

struct ClearAirSource {
  std::vector<float> q0;      // the extra Q0 per voxel (0 in clear air)
  std::vector<glm::vec3> q1;  // the extra Q1 per voxel
  std::size_t border_voxels = 0;
};

// The extra source of one iteration from a finished bake of this medium and lighting. Border
// voxels' cubes run in parallel (each cube one serial computation; each dense voxel one serial
// sum), so the result is bit-identical for every thread count. cube_subcells: 1..16.
[[nodiscard]] Result<ClearAirSource> clear_air_source(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake,
                                                      int cube_subcells, const jobs::ParallelFor& parallel = {});

// s.clear_air_iterations re-solves of a finished bake: each replaces the previous one's extra
// source with clear_air_source of the latest solve, added to `direct` (the incident radiance
// the first solve had). The returned bake keeps the first solve's incident, assemble and solve
// times, adds the iterations' wall time to clear_air_ms and each re-solve's cycles to
// clear_air_cycles. on_iteration(i, count) is called before iteration i (may be empty).
[[nodiscard]] Result<CloudBake> iterate_clear_air(const CloudMedium& m, const CloudLighting& l, const IncidentRadiance& direct,
                                                  CloudBake bake, const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                                  const std::function<void(std::uint32_t, std::uint32_t)>& on_iteration = {});

}  // namespace brume::clouds

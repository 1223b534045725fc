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
#include <span>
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

// The extra sources of up to three colour channels of one medium at once: bakes[c] and
// lighting[c] are channel c (as many lightings as bakes), and each border voxel's viewing cube is
// rendered once for all of them (render_viewing_cube_channels). A channel's arithmetic is that of
// clear_air_source on its own bake alone, so each result is clear_air_source's bit for bit. The
// channels share the cubes' transmittance, so their dense masks and sun transmittances (grey
// medium) must be equal: an error names the channel that differs.
[[nodiscard]] Result<std::vector<ClearAirSource>> clear_air_sources(const CloudMedium& m, std::span<const CloudLighting> lighting,
                                                                    std::span<const CloudBake> bakes, int cube_subcells,
                                                                    const jobs::ParallelFor& parallel = {});

// s.clear_air_iterations re-solves of a finished bake: each replaces the previous one's extra
// source with clear_air_source of the latest solve, added to `direct` (the incident radiance
// the first solve had). The returned bake keeps the first solve's incident, assemble and solve
// times, adds the iterations' wall time to clear_air_ms and each re-solve's cycles to
// clear_air_cycles. on_iteration(i, count) is called before iteration i (may be empty).
[[nodiscard]] Result<CloudBake> iterate_clear_air(const CloudMedium& m, const CloudLighting& l, const IncidentRadiance& direct,
                                                  CloudBake bake, const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                                  const std::function<void(std::uint32_t, std::uint32_t)>& on_iteration = {});

// iterate_clear_air of up to three channels together: each iteration renders the border voxels'
// cubes once for all channels (clear_air_sources), then re-solves each channel. Channel c of the
// result is iterate_clear_air(m, lighting[c], direct[c], bakes[c], ...) bit for bit, except that
// every channel's clear_air_ms is the wall time of the joint iterations (spent once, not per
// channel). lighting, direct and bakes: the same count, 1..3.
[[nodiscard]] Result<std::vector<CloudBake>> iterate_clear_air_channels(
    const CloudMedium& m, std::span<const CloudLighting> lighting, std::span<const IncidentRadiance> direct,
    std::vector<CloudBake> bakes, const CloudBakeSettings& s, jobs::JobSystem* jobs,
    const std::function<void(std::uint32_t, std::uint32_t)>& on_iteration = {});

}  // namespace brume::clouds

// Border voxels' viewing cubes fed back into the cloud as extra first-scattered source.
#include "brume/clouds/cloud_clear_air.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/cloud_viewing_cube.hpp"
#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"
#include "brume/jobs/job_system.hpp"

namespace brume::clouds {

Result<ClearAirSource> clear_air_source(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake,
                                        int cube_subcells, const jobs::ParallelFor& parallel) {
  BRUME_TRY(validate(m));
  BRUME_TRY(validate(l));
  const std::size_t n = m.voxel_count();
  if (bake.dense.size() != n || bake.i0.size() != n || bake.incident.sun_transmittance.size() != n)
    return make_error(code(CloudsErrc::invalid_settings), "clear air: the bake has {} voxels, the medium {}", bake.dense.size(), n);
  if (cube_subcells < 1 || cube_subcells > 16)
    return make_error(code(CloudsErrc::invalid_settings), "clear air: cube_subcells: {} (must be in 1..16)", cube_subcells);
  // Border voxels: clear, with a dense face neighbour.
  std::vector<std::int32_t> border_of(n, -1);
  std::vector<std::size_t> border;
  const std::size_t stride[3] = {1, m.size[0], static_cast<std::size_t>(m.size[0]) * m.size[1]};
  for (std::uint32_t z = 0; z < m.size[2]; ++z)
    for (std::uint32_t y = 0; y < m.size[1]; ++y)
      for (std::uint32_t x = 0; x < m.size[0]; ++x) {
        const std::size_t p = m.index(x, y, z);
        if (bake.dense[p]) continue;
        const std::uint32_t c[3] = {x, y, z};
        bool next_to_dense = false;
        for (std::size_t a = 0; a < 3 && !next_to_dense; ++a) {
          if (c[a] > 0 && bake.dense[p - stride[a]]) next_to_dense = true;
          if (c[a] + 1 < m.size[a] && bake.dense[p + stride[a]]) next_to_dense = true;
        }
        if (next_to_dense) {
          border_of[p] = static_cast<std::int32_t>(border.size());
          border.push_back(p);
        }
      }
  ClearAirSource out;
  out.q0.assign(n, 0.0f);
  out.q1.assign(n, glm::vec3(0.0f));
  out.border_voxels = border.size();
  if (border.empty()) return out;

  const GatherFields fields = gather_fields(m, l, bake);
  ViewingCubeSettings cs;
  cs.subcells = cube_subcells;
  cs.gather.sky_background = false;  // the sky reaches every voxel through the incident walk already
  std::vector<ViewingCube> cubes(border.size());
  std::vector<std::uint8_t> failed(border.size(), 0);
  parallel(static_cast<std::uint32_t>(border.size()), 16, [&](std::uint32_t b0, std::uint32_t b1) {
    for (std::uint32_t b = b0; b < b1; ++b) {
      const std::size_t p = border[b];
      const auto x = static_cast<std::uint32_t>(p % m.size[0]);
      const auto y = static_cast<std::uint32_t>((p / m.size[0]) % m.size[1]);
      const auto z = static_cast<std::uint32_t>(p / stride[2]);
      auto cube = render_viewing_cube(fields, l, m.voxel_centre_m(x, y, z), cs);
      if (cube.ok()) cubes[b] = *cube;
      else failed[b] = 1;
    }
  });
  for (const std::uint8_t f : failed)
    if (f) return make_error(code(CloudsErrc::invalid_settings), "clear air: a border voxel's viewing cube failed");

  const auto& bins = direction_bins();
  const double far = glm::length(m.extent_m());
  const double scale = m.albedo / (4.0 * std::numbers::pi);
  parallel(static_cast<std::uint32_t>(n), 4096, [&](std::uint32_t v0, std::uint32_t v1) {
    for (std::uint32_t v = v0; v < v1; ++v) {
      if (!bake.dense[v]) continue;
      const auto x = static_cast<std::uint32_t>(v % m.size[0]);
      const auto y = static_cast<std::uint32_t>((v / m.size[0]) % m.size[1]);
      const auto z = static_cast<std::uint32_t>(v / stride[2]);
      const glm::dvec3 centre = m.voxel_centre_m(x, y, z);
      double s0 = 0.0;
      glm::dvec3 s1(0.0);
      for (std::size_t j = 0; j < kDirectionBins; ++j) {
        double tau = 0.0, L = 0.0;
        traverse_grid(m, centre, -bins[j].direction, far, [&](std::size_t p, double t0, double t1) {
          if (border_of[p] >= 0) {
            L = cubes[static_cast<std::size_t>(border_of[p])].radiance[j];
            return false;
          }
          tau += static_cast<double>(m.extinction[p]) * (t1 - t0);
          return true;
        });
        if (L == 0.0) continue;
        const double T = std::exp(-tau);
        s0 += L * bins[j].solid_angle * T;
        s1 += L * T * bins[j].moment;
      }
      const double k = scale * static_cast<double>(m.extinction[v]);
      out.q0[v] = static_cast<float>(k * s0);
      out.q1[v] = glm::vec3(k * m.g * s1);
    }
  });
  return out;
}

Result<CloudBake> iterate_clear_air(const CloudMedium& m, const CloudLighting& l, const IncidentRadiance& direct, CloudBake bake,
                                    const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                    const std::function<void(std::uint32_t, std::uint32_t)>& on_iteration) {
  const auto t0 = std::chrono::steady_clock::now();
  const jobs::ParallelFor parallel = jobs ? jobs::ParallelFor(*jobs) : jobs::ParallelFor();
  CloudBakeSettings resolve = s;
  resolve.progress = nullptr;
  const CloudBakeTimings first = bake.timings;
  std::vector<std::uint32_t> cycles;
  std::size_t border = 0;
  // Each iteration replaces the previous one's extra source: its cubes see the whole cloud's
  // light of the latest solve, which already holds the earlier feedback.
  for (std::uint32_t it = 0; it < s.clear_air_iterations; ++it) {
    if (on_iteration) on_iteration(it, s.clear_air_iterations);
    auto extra = clear_air_source(m, l, bake, s.clear_air_cube_subcells, parallel);
    if (!extra.ok()) return extra.error();
    border = extra->border_voxels;
    IncidentRadiance fed = direct;
    for (std::size_t i = 0; i < fed.q0.size(); ++i) {
      fed.q0[i] += extra->q0[i];
      fed.q1[i] += extra->q1[i];
    }
    auto next = bake_cloud_from_incident(m, std::move(fed), resolve, jobs);
    if (!next.ok()) return next;
    cycles.push_back(next->cycles);
    bake = std::move(*next);
  }
  bake.timings = first;
  bake.timings.clear_air_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  bake.clear_air_cycles = std::move(cycles);
  bake.border_voxels = border;
  return bake;
}

}  // namespace brume::clouds

// Border voxels' viewing cubes fed back into the cloud as extra first-scattered source.
#include "brume/clouds/cloud_clear_air.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/cloud_viewing_cube.hpp"
#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"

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

}  // namespace brume::clouds

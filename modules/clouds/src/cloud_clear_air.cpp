// Border voxels' viewing cubes fed back into the cloud as extra first-scattered source.
#include "brume/clouds/cloud_clear_air.hpp"

#include <array>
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
  auto sources = clear_air_sources(m, std::span<const CloudLighting>(&l, 1), std::span<const CloudBake>(&bake, 1),
                                   cube_subcells, parallel);
  if (!sources.ok()) return sources.error();
  return std::move((*sources)[0]);
}

Result<std::vector<ClearAirSource>> clear_air_sources(const CloudMedium& m, std::span<const CloudLighting> lighting,
                                                      std::span<const CloudBake> bakes, int cube_subcells,
                                                      const jobs::ParallelFor& parallel) {
  BRUME_TRY(validate(m));
  const std::size_t nc = bakes.size();
  if (nc < 1 || nc > 3 || lighting.size() != nc)
    return make_error(code(CloudsErrc::invalid_settings), "clear air: {} bakes and {} lightings (must be the same count, 1..3)",
                      nc, lighting.size());
  const std::size_t n = m.voxel_count();
  for (std::size_t c = 0; c < nc; ++c) {
    BRUME_TRY(validate(lighting[c]));
    const CloudBake& bake = bakes[c];
    if (bake.dense.size() != n || bake.i0.size() != n || bake.incident.sun_transmittance.size() != n)
      return make_error(code(CloudsErrc::invalid_settings), "clear air: channel {}: the bake has {} voxels, the medium {}", c,
                        bake.dense.size(), n);
    if (bake.dense != bakes[0].dense || bake.incident.sun_transmittance != bakes[0].incident.sun_transmittance)
      return make_error(code(CloudsErrc::invalid_settings),
                        "clear air: channel {}: its dense mask or sun transmittance differs from channel 0's", c);
  }
  if (cube_subcells < 1 || cube_subcells > 16)
    return make_error(code(CloudsErrc::invalid_settings), "clear air: cube_subcells: {} (must be in 1..16)", cube_subcells);
  const std::vector<std::uint8_t>& dense = bakes[0].dense;
  // Border voxels: clear, with a dense face neighbour.
  std::vector<std::int32_t> border_of(n, -1);
  std::vector<std::size_t> border;
  const std::size_t stride[3] = {1, m.size[0], static_cast<std::size_t>(m.size[0]) * m.size[1]};
  for (std::uint32_t z = 0; z < m.size[2]; ++z)
    for (std::uint32_t y = 0; y < m.size[1]; ++y)
      for (std::uint32_t x = 0; x < m.size[0]; ++x) {
        const std::size_t p = m.index(x, y, z);
        if (dense[p]) continue;
        const std::uint32_t c[3] = {x, y, z};
        bool next_to_dense = false;
        for (std::size_t a = 0; a < 3 && !next_to_dense; ++a) {
          if (c[a] > 0 && dense[p - stride[a]]) next_to_dense = true;
          if (c[a] + 1 < m.size[a] && dense[p + stride[a]]) next_to_dense = true;
        }
        if (next_to_dense) {
          border_of[p] = static_cast<std::int32_t>(border.size());
          border.push_back(p);
        }
      }
  std::vector<ClearAirSource> out(nc);
  for (ClearAirSource& o : out) {
    o.q0.assign(n, 0.0f);
    o.q1.assign(n, glm::vec3(0.0f));
    o.border_voxels = border.size();
  }
  if (border.empty()) return out;

  // Channel c of the fields is bakes[c]'s, as gather_fields gives it for that bake alone.
  GatherFields fields = gather_fields(m, lighting[0], bakes[0]);
  for (std::size_t c = 1; c < nc; ++c) fields.channels[c] = gather_fields(m, lighting[c], bakes[c]).channels[0];
  fields.channel_count = static_cast<std::uint32_t>(nc);
  ViewingCubeSettings cs;
  cs.subcells = cube_subcells;
  cs.gather.sky_background = false;  // the sky reaches every voxel through the incident walk already
  std::vector<std::array<ViewingCube, 3>> cubes(border.size());
  std::vector<std::uint8_t> failed(border.size(), 0);
  parallel(static_cast<std::uint32_t>(border.size()), 16, [&](std::uint32_t b0, std::uint32_t b1) {
    for (std::uint32_t b = b0; b < b1; ++b) {
      const std::size_t p = border[b];
      const auto x = static_cast<std::uint32_t>(p % m.size[0]);
      const auto y = static_cast<std::uint32_t>((p / m.size[0]) % m.size[1]);
      const auto z = static_cast<std::uint32_t>(p / stride[2]);
      auto cube = render_viewing_cube_channels(fields, lighting, m.voxel_centre_m(x, y, z), cs);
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
      if (!dense[v]) continue;
      const auto x = static_cast<std::uint32_t>(v % m.size[0]);
      const auto y = static_cast<std::uint32_t>((v / m.size[0]) % m.size[1]);
      const auto z = static_cast<std::uint32_t>(v / stride[2]);
      const glm::dvec3 centre = m.voxel_centre_m(x, y, z);
      std::array<double, 3> s0{};
      std::array<glm::dvec3, 3> s1{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
      for (std::size_t j = 0; j < kDirectionBins; ++j) {
        // One walk back to the border for every channel: the grey medium's tau is theirs alike.
        double tau = 0.0;
        std::int32_t hit = -1;
        traverse_grid(m, centre, -bins[j].direction, far, [&](std::size_t p, double t0, double t1) {
          if (border_of[p] >= 0) {
            hit = border_of[p];
            return false;
          }
          tau += static_cast<double>(m.extinction[p]) * (t1 - t0);
          return true;
        });
        if (hit < 0) continue;
        const double T = std::exp(-tau);
        for (std::size_t c = 0; c < nc; ++c) {
          const double L = cubes[static_cast<std::size_t>(hit)][c].radiance[j];
          if (L == 0.0) continue;
          s0[c] += L * bins[j].solid_angle * T;
          s1[c] += L * T * bins[j].moment;
        }
      }
      const double k = scale * static_cast<double>(m.extinction[v]);
      for (std::size_t c = 0; c < nc; ++c) {
        out[c].q0[v] = static_cast<float>(k * s0[c]);
        out[c].q1[v] = glm::vec3(k * m.g * s1[c]);
      }
    }
  });
  return out;
}

Result<CloudBake> iterate_clear_air(const CloudMedium& m, const CloudLighting& l, const IncidentRadiance& direct, CloudBake bake,
                                    const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                    const std::function<void(std::uint32_t, std::uint32_t)>& on_iteration) {
  std::vector<CloudBake> one;
  one.push_back(std::move(bake));
  auto out = iterate_clear_air_channels(m, std::span<const CloudLighting>(&l, 1), std::span<const IncidentRadiance>(&direct, 1),
                                        std::move(one), s, jobs, on_iteration);
  if (!out.ok()) return out.error();
  return std::move((*out)[0]);
}

Result<std::vector<CloudBake>> iterate_clear_air_channels(const CloudMedium& m, std::span<const CloudLighting> lighting,
                                                          std::span<const IncidentRadiance> direct, std::vector<CloudBake> bakes,
                                                          const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                                          const std::function<void(std::uint32_t, std::uint32_t)>& on_iteration) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t nc = bakes.size();
  if (nc < 1 || nc > 3 || lighting.size() != nc || direct.size() != nc)
    return make_error(code(CloudsErrc::invalid_settings),
                      "clear air: {} bakes, {} lightings and {} direct incident fields (must be the same count, 1..3)", nc,
                      lighting.size(), direct.size());
  const jobs::ParallelFor parallel = jobs ? jobs::ParallelFor(*jobs) : jobs::ParallelFor();
  CloudBakeSettings resolve = s;
  resolve.progress = nullptr;
  std::vector<CloudBakeTimings> first;
  for (const CloudBake& b : bakes) first.push_back(b.timings);
  std::vector<std::vector<std::uint32_t>> cycles(nc);
  std::size_t border = 0;
  // Each iteration replaces the previous one's extra source: its cubes see the whole cloud's
  // light of the latest solve, which already holds the earlier feedback.
  for (std::uint32_t it = 0; it < s.clear_air_iterations; ++it) {
    if (on_iteration) on_iteration(it, s.clear_air_iterations);
    auto extra = clear_air_sources(m, lighting, bakes, s.clear_air_cube_subcells, parallel);
    if (!extra.ok()) return extra.error();
    border = (*extra)[0].border_voxels;
    for (std::size_t c = 0; c < nc; ++c) {
      IncidentRadiance fed = direct[c];
      const ClearAirSource& e = (*extra)[c];
      if (fed.q0.size() != e.q0.size() || fed.q1.size() != e.q1.size())
        return make_error(code(CloudsErrc::invalid_settings), "clear air: channel {}: the direct incident radiance has {} voxels, the medium {}",
                          c, fed.q0.size(), e.q0.size());
      for (std::size_t i = 0; i < fed.q0.size(); ++i) {
        fed.q0[i] += e.q0[i];
        fed.q1[i] += e.q1[i];
      }
      auto next = bake_cloud_from_incident(m, std::move(fed), resolve, jobs);
      if (!next.ok()) return next.error();
      cycles[c].push_back(next->cycles);
      bakes[c] = std::move(*next);
    }
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t c = 0; c < nc; ++c) {
    bakes[c].timings = first[c];
    bakes[c].timings.clear_air_ms = ms;
    bakes[c].clear_air_cycles = std::move(cycles[c]);
    bakes[c].border_voxels = border;
  }
  return bakes;
}

}  // namespace brume::clouds

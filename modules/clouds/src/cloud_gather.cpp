// The CPU final gather: exact voxel walks, single scattering of the sun, the diffusion's in-scattering.
#include "brume/clouds/cloud_gather.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"
#include "brume/clouds/henyey_greenstein.hpp"

namespace brume::clouds {

namespace {

// Trilinear interpolation between voxel centres at p; `use(i)` selects the voxels that count (the
// weights are renormalised over them). Returns false where none of the 8 counts.
template <class Use, class Get, class T>
bool interpolate(const CloudMedium& m, const glm::dvec3& p, Use&& use, Get&& get, T& out) {
  const glm::dvec3 c = (p - m.origin_m) / m.spacing_m - 0.5;
  std::int64_t i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double hi = static_cast<double>(m.size[static_cast<std::size_t>(a)] - 1);
    const double x = std::clamp(c[a], 0.0, hi);
    i0[a] = std::min(static_cast<std::int64_t>(std::floor(x)), static_cast<std::int64_t>(hi));
    f[a] = x - static_cast<double>(i0[a]);
  }
  T sum{};
  double w = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    std::uint32_t q[3];
    double wc = 1.0;
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      const int bit = (corner >> a) & 1;
      const std::int64_t qi = i0[a] + bit;
      if (qi >= static_cast<std::int64_t>(m.size[static_cast<std::size_t>(a)])) inside = false;
      q[a] = static_cast<std::uint32_t>(std::min<std::int64_t>(qi, m.size[static_cast<std::size_t>(a)] - 1));
      wc *= bit ? f[a] : 1.0 - f[a];
    }
    if (!inside || wc == 0.0) continue;
    const std::size_t idx = m.index(q[0], q[1], q[2]);
    if (!use(idx)) continue;
    sum += wc * get(idx);
    w += wc;
  }
  if (w <= 0.0) return false;
  out = sum / w;
  return true;
}

}  // namespace

Status validate(const GatherSettings& s) {
  if (s.substeps < 1 || s.substeps > 64)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: substeps: {} (must be in [1, 64])", s.substeps);
  return {};
}

Result<CloudImage> gather_cloud(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake, const CloudCamera& camera,
                                const GatherSettings& s, const jobs::ParallelFor& parallel) {
  BRUME_TRY(validate(m));
  BRUME_TRY(validate(l));
  BRUME_TRY(validate(camera));
  BRUME_TRY(validate(s));
  const std::size_t n = m.voxel_count();
  if (bake.i0.size() != n || bake.flux.size() != n || bake.dense.size() != n || bake.incident.sun_transmittance.size() != n ||
      bake.incident.sky_mean.size() != n || bake.incident.sky_flux.size() != n)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: the bake has {} voxels, the medium {}", bake.i0.size(), n);
  CloudImage img;
  img.width = camera.width;
  img.height = camera.height;
  img.radiance.assign(static_cast<std::size_t>(camera.width) * camera.height, 0.0f);
  img.transmittance.assign(img.radiance.size(), 1.0f);
  const double far = 1e12;
  parallel(camera.height, 1, [&](std::uint32_t y0, std::uint32_t y1) {
    for (std::uint32_t y = y0; y < y1; ++y) {
      for (std::uint32_t x = 0; x < camera.width; ++x) {
        const glm::dvec3 dir = pixel_direction(camera, x, y);
        const glm::dvec3 towards_camera = -dir;
        const double phase_sun = hg_phase(m.g, glm::dot(l.sun_travel, towards_camera));
        double T = 1.0, L = 0.0;
        traverse_grid(m, camera.position_m, dir, far, [&](std::size_t v, double t0, double t1) {
          const double kappa = m.extinction[v];
          if (kappa <= 0.0) return true;
          const double dt = (t1 - t0) / s.substeps;
          const double piece = std::exp(-kappa * dt);
          for (std::uint32_t k = 0; k < s.substeps; ++k) {
            const glm::dvec3 p = camera.position_m + dir * (t0 + (k + 0.5) * dt);
            double J = 0.0;
            if (s.single_scattering) {
              double Ts = 0.0;
              interpolate(m, p, [](std::size_t) { return true; },
                          [&](std::size_t i) { return static_cast<double>(bake.incident.sun_transmittance[i]); }, Ts);
              J += phase_sun * l.sun_irradiance * Ts;
              double R0 = 0.0;
              glm::dvec3 R1(0.0);
              auto all = [](std::size_t) { return true; };
              interpolate(m, p, all, [&](std::size_t i) { return static_cast<double>(bake.incident.sky_mean[i]); }, R0);
              interpolate(m, p, all, [&](std::size_t i) { return glm::dvec3(bake.incident.sky_flux[i]); }, R1);
              J += std::max(0.0, R0 + 3.0 * m.g * glm::dot(R1, towards_camera));
            }
            if (s.diffusion && bake.dense[v]) {
              double I0 = 0.0;
              glm::dvec3 flux(0.0);
              auto dense = [&](std::size_t i) { return bake.dense[i] != 0; };
              interpolate(m, p, dense, [&](std::size_t i) { return static_cast<double>(bake.i0[i]); }, I0);
              if (s.diffusion_first_moment)
                interpolate(m, p, dense, [&](std::size_t i) { return glm::dvec3(bake.flux[i]); }, flux);
              J += std::max(0.0, I0 + 3.0 * m.g * glm::dot(flux, towards_camera));
            }
            // a kappa J integrated against the transmittance over the piece: a J T (1 - e^{-kappa dt}).
            L += m.albedo * J * T * (1.0 - piece);
            T *= piece;
          }
          return true;
        });
        if (s.sky_background) L += T * sky_radiance(l, dir);
        const std::size_t px = static_cast<std::size_t>(y) * camera.width + x;
        img.radiance[px] = static_cast<float>(L);
        img.transmittance[px] = static_cast<float>(T);
      }
    }
  });
  return img;
}

}  // namespace brume::clouds

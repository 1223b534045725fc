// The CPU final gather: exact voxel walks, single scattering of the sun, the diffusion's in-scattering.
#include "brume/clouds/cloud_gather.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"
#include "brume/clouds/henyey_greenstein.hpp"

namespace brume::clouds {

namespace {

// The trilinear stencil between voxel centres at a point: the corners inside the grid with a
// non-zero weight, in corner order (x fastest). Fields are averaged over the corners a predicate
// keeps, the weights renormalised over them.
struct Stencil {
  std::array<std::size_t, 8> index{};
  std::array<double, 8> weight{};
  int count = 0;
};

Stencil stencil_at(const CloudMedium& m, const glm::dvec3& p) {
  const glm::dvec3 c = (p - m.origin_m) / m.spacing_m - 0.5;
  std::int64_t i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double hi = static_cast<double>(m.size[static_cast<std::size_t>(a)] - 1);
    const double x = std::clamp(c[a], 0.0, hi);
    i0[a] = std::min(static_cast<std::int64_t>(std::floor(x)), static_cast<std::int64_t>(hi));
    f[a] = x - static_cast<double>(i0[a]);
  }
  Stencil st;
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
    st.index[static_cast<std::size_t>(st.count)] = m.index(q[0], q[1], q[2]);
    st.weight[static_cast<std::size_t>(st.count)] = wc;
    ++st.count;
  }
  return st;
}

// The field's average over the stencil's corners that `use` keeps; false (out untouched) if none.
template <class Use, class Get, class T>
bool average(const Stencil& st, Use&& use, Get&& get, T& out) {
  T sum{};
  double w = 0.0;
  for (int i = 0; i < st.count; ++i) {
    const std::size_t idx = st.index[static_cast<std::size_t>(i)];
    if (!use(idx)) continue;
    const double wc = st.weight[static_cast<std::size_t>(i)];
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

GatherFields gather_fields(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake) {
  GatherFields f;
  f.medium = &m;
  f.sun_travel = l.sun_travel;
  f.sun_transmittance = bake.incident.sun_transmittance;
  f.dense = bake.dense;
  f.channels[0] = {l.sun_irradiance, bake.i0, bake.flux, bake.incident.sky_mean, bake.incident.sky_flux};
  f.channel_count = 1;
  return f;
}

RayGather gather_ray(const GatherFields& f, const glm::dvec3& origin, const glm::dvec3& dir, double t_max,
                     const GatherSettings& s) {
  const CloudMedium& m = *f.medium;
  const std::uint32_t nc = f.channel_count;
  RayGather out;
  double box_t0 = 0.0, box_t1 = 0.0;
  if (!clip_to_box(m, origin, dir, t_max, box_t0, box_t1)) return out;
  out.entry_t = box_t0;
  const glm::dvec3 towards_camera = -dir;
  const double phase_sun = hg_phase(m.g, glm::dot(f.sun_travel, towards_camera));
  const auto all = [](std::size_t) { return true; };
  const auto dense = [&](std::size_t i) { return f.dense[i] != 0; };
  double T = 1.0;
  std::array<double, 3>& L = out.radiance;
  traverse_grid(m, origin, dir, t_max, [&](std::size_t v, double t0, double t1) {
    const double kappa = m.extinction[v];
    if (kappa <= 0.0) return true;
    const double dt = (t1 - t0) / s.substeps;
    const double piece = std::exp(-kappa * dt);
    for (std::uint32_t k = 0; k < s.substeps; ++k) {
      const glm::dvec3 p = origin + dir * (t0 + (k + 0.5) * dt);
      const Stencil st = stencil_at(m, p);
      std::array<double, 3> J{};
      if (s.single_scattering) {
        double Ts = 0.0;
        average(st, all, [&](std::size_t i) { return static_cast<double>(f.sun_transmittance[i]); }, Ts);
        for (std::uint32_t c = 0; c < nc; ++c) {
          const GatherChannel& ch = f.channels[c];
          double R0 = 0.0;
          glm::dvec3 R1(0.0);
          average(st, all, [&](std::size_t i) { return static_cast<double>(ch.sky_mean[i]); }, R0);
          average(st, all, [&](std::size_t i) { return glm::dvec3(ch.sky_flux[i]); }, R1);
          J[c] += phase_sun * ch.sun_irradiance * Ts;
          J[c] += std::max(0.0, R0 + 3.0 * m.g * glm::dot(R1, towards_camera));
        }
      }
      if (s.diffusion && f.dense[v]) {
        for (std::uint32_t c = 0; c < nc; ++c) {
          const GatherChannel& ch = f.channels[c];
          double I0 = 0.0;
          glm::dvec3 flux(0.0);
          average(st, dense, [&](std::size_t i) { return static_cast<double>(ch.i0[i]); }, I0);
          if (s.diffusion_first_moment) average(st, dense, [&](std::size_t i) { return glm::dvec3(ch.flux[i]); }, flux);
          J[c] += std::max(0.0, I0 + 3.0 * m.g * glm::dot(flux, towards_camera));
        }
      }
      // a kappa J integrated against the transmittance over the piece: a J T (1 - e^{-kappa dt}).
      for (std::uint32_t c = 0; c < nc; ++c) L[c] += m.albedo * J[c] * T * (1.0 - piece);
      T *= piece;
    }
    return true;
  });
  out.transmittance = T;
  return out;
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
  const GatherFields fields = gather_fields(m, l, bake);
  const double far = 1e12;
  parallel(camera.height, 1, [&](std::uint32_t y0, std::uint32_t y1) {
    for (std::uint32_t y = y0; y < y1; ++y) {
      for (std::uint32_t x = 0; x < camera.width; ++x) {
        const glm::dvec3 dir = pixel_direction(camera, x, y);
        const RayGather r = gather_ray(fields, camera.position_m, dir, far, s);
        double L = r.radiance[0];
        if (s.sky_background) L += r.transmittance * sky_radiance(l, dir);
        const std::size_t px = static_cast<std::size_t>(y) * camera.width + x;
        img.radiance[px] = static_cast<float>(L);
        img.transmittance[px] = static_cast<float>(r.transmittance);
      }
    }
  });
  return img;
}

}  // namespace brume::clouds

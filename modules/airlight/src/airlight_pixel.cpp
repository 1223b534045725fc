// Pixel radiance: per light, the ray's (dsv, γ) and the surface's (d_sp, θs, θs') from world-space geometry.
#include "brume/airlight/airlight_pixel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "brume/airlight/airlight_exact.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/airlight/surface_radiance.hpp"

namespace brume::airlight {

namespace {

struct LightGeometry {
  AirlightRay ray;
  SurfaceSample surf;
};

// Channel-independent geometry; with_channel() fills κt, I0, kd, ks per channel.
LightGeometry geometry(const PixelInput& px, const PointLightSample& light) {
  LightGeometry g;
  const math::DVec3 to_light = light.position - px.eye;
  g.ray.dsv = glm::length(to_light);
  g.ray.gamma = g.ray.dsv > 0.0 ? std::acos(std::clamp(glm::dot(px.view_dir, to_light) / g.ray.dsv, -1.0, 1.0)) : 0.0;
  g.ray.length = px.hit ? px.depth : std::numeric_limits<double>::infinity();
  if (px.hit) {
    const math::DVec3 p = px.eye + px.depth * px.view_dir;
    const math::DVec3 l = light.position - p;
    g.surf.dsp = glm::length(l);
    const math::DVec3 ldir = g.surf.dsp > 0.0 ? l / g.surf.dsp : px.normal;
    const math::DVec3 r = glm::reflect(px.view_dir, px.normal);
    g.surf.cos_theta_s = glm::dot(px.normal, ldir);
    g.surf.cos_theta_r = glm::dot(r, ldir);
    g.surf.n = std::max(1.0, px.phong_n);
  }
  return g;
}

LightGeometry with_channel(LightGeometry g, const PixelInput& px, const PointLightSample& light, double kt,
                           std::size_t ch) {
  g.ray.kt = kt;
  g.ray.intensity = light.intensity[ch];
  g.surf.kd = px.kd[ch];
  g.surf.ks = px.ks[ch];
  return g;
}

}  // namespace

std::array<double, 3> pixel_radiance_exact(const PixelInput& px, const Medium& m,
                                           std::span<const PointLightSample> lights) {
  std::array<double, 3> la{}, lp{};
  for (const auto& light : lights) {
    const LightGeometry base = geometry(px, light);
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const double kt = m.kt[ch];
      const LightGeometry g = with_channel(base, px, light, kt, ch);
      // Single scattering: in-scattering is σs = albedo·κt, extinction stays κt.
      la[ch] += m.albedo[ch] * airlight_exact(g.ray, m.phase);
      if (px.hit)
        lp[ch] += surface_direct(g.surf, kt, g.ray.intensity) +
                  m.albedo[ch] * surface_airlight_exact(g.surf, kt, g.ray.intensity, m.phase);
    }
  }
  std::array<double, 3> out{};
  for (std::size_t ch = 0; ch < 3; ++ch) out[ch] = (px.hit ? std::exp(-m.kt[ch] * px.depth) * lp[ch] : 0.0) + la[ch];
  return out;
}

std::array<float, 3> pixel_radiance_tabulated(const PixelInput& px, const Medium& m,
                                              std::span<const PointLightSample> lights,
                                              const AirlightTables& tables) {
  const bool exact = m.phase.mode == PhaseMode::kExact;
  const HTable& h = exact ? tables.h_exact : tables.h_legendre;
  const JTable& j = exact ? tables.j_exact : tables.j_legendre;
  // Everything that does not depend on the channel is computed once per light (as the shader does):
  // the ray's and the surface's table coordinates, the Phong power; per channel only κt and I0 enter.
  const PhaseWeights pw = phase_weights(m.phase);
  std::array<float, 3> kt{}, albedo{};
  for (std::size_t ch = 0; ch < 3; ++ch) {
    kt[ch] = static_cast<float>(m.kt[ch]);
    albedo[ch] = static_cast<float>(m.albedo[ch]);
  }
  std::array<float, 3> la{}, lp{};
  for (const auto& light : lights) {
    const LightGeometry base = geometry(px, light);
    const RayGeometryF ray = ray_geometry(base.ray);
    SurfaceGeometryF surf;
    float diffuse_cos = 0.0f, phong_pow = 0.0f, inv_d2 = 0.0f;
    if (px.hit) {
      surf = surface_geometry(base.surf);
      diffuse_cos = std::max(0.0f, surf.cos_s);
      phong_pow = std::pow(std::max(0.0f, surf.cos_r), static_cast<float>(base.surf.n));
      inv_d2 = 1.0f / (surf.d * surf.d);
    }
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const auto intensity = static_cast<float>(light.intensity[ch]);
      la[ch] += albedo[ch] * airlight_tabulated(ray, kt[ch], intensity, m.phase, pw, h);
      if (px.hit) {
        const auto kd = static_cast<float>(px.kd[ch]), ks = static_cast<float>(px.ks[ch]);
        // Lp,d (Eq. 10) and Lp,a (Eq. 16), as surface_direct / surface_airlight_tabulated.
        const float direct = intensity * std::exp(-kt[ch] * surf.d) * inv_d2 * (kd * diffuse_cos + ks * phong_pow);
        const auto terms = surface_airlight_terms(surf, kt[ch], intensity, pw, j);
        lp[ch] += direct + albedo[ch] * std::max(0.0f, kd * terms[0] + ks * terms[1]);
      }
    }
  }
  std::array<float, 3> out{};
  for (std::size_t ch = 0; ch < 3; ++ch)
    out[ch] = (px.hit ? std::exp(-static_cast<float>(m.kt[ch] * px.depth)) * lp[ch] : 0.0f) + la[ch];
  return out;
}

std::array<float, 3> pixel_surface_airlight_tabulated(const PixelInput& px, const Medium& m,
                                                      std::span<const PointLightSample> lights,
                                                      const AirlightTables& tables) {
  std::array<float, 3> out{};
  if (!px.hit) return out;
  const bool exact = m.phase.mode == PhaseMode::kExact;
  const JTable& j = exact ? tables.j_exact : tables.j_legendre;
  const PhaseWeights pw = phase_weights(m.phase);
  for (const auto& light : lights) {
    const LightGeometry base = geometry(px, light);
    const SurfaceGeometryF surf = surface_geometry(base.surf);
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const auto intensity = static_cast<float>(light.intensity[ch]);
      const auto kd = static_cast<float>(px.kd[ch]), ks = static_cast<float>(px.ks[ch]);
      const auto terms = surface_airlight_terms(surf, static_cast<float>(m.kt[ch]), intensity, pw, j);
      out[ch] += static_cast<float>(m.albedo[ch]) * std::max(0.0f, kd * terms[0] + ks * terms[1]);
    }
  }
  return out;
}

std::array<float, 3> pixel_inscatter_tabulated(const PixelInput& px, const Medium& m,
                                               std::span<const PointLightSample> lights,
                                               const AirlightTables& tables) {
  const bool exact = m.phase.mode == PhaseMode::kExact;
  const HTable& h = exact ? tables.h_exact : tables.h_legendre;
  const PhaseWeights pw = phase_weights(m.phase);
  std::array<float, 3> out{};
  for (const auto& light : lights) {
    const RayGeometryF ray = ray_geometry(geometry(px, light).ray);
    for (std::size_t ch = 0; ch < 3; ++ch)
      out[ch] += static_cast<float>(m.albedo[ch]) *
                 airlight_tabulated(ray, static_cast<float>(m.kt[ch]), static_cast<float>(light.intensity[ch]), m.phase,
                                    pw, h);
  }
  return out;
}

}  // namespace brume::airlight

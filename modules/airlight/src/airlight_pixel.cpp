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
  std::array<float, 3> la{}, lp{};
  for (const auto& light : lights) {
    const LightGeometry base = geometry(px, light);
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const double kt = m.kt[ch];
      const LightGeometry g = with_channel(base, px, light, kt, ch);
      const auto albedo = static_cast<float>(m.albedo[ch]);
      la[ch] += albedo * airlight_tabulated(g.ray, m.phase, h);
      if (px.hit)
        lp[ch] += static_cast<float>(surface_direct(g.surf, kt, g.ray.intensity)) +
                  albedo * surface_airlight_tabulated(g.surf, kt, g.ray.intensity, m.phase, j);
    }
  }
  std::array<float, 3> out{};
  for (std::size_t ch = 0; ch < 3; ++ch)
    out[ch] = (px.hit ? std::exp(-static_cast<float>(m.kt[ch] * px.depth)) * lp[ch] : 0.0f) + la[ch];
  return out;
}

}  // namespace brume::airlight

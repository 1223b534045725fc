// C++ float twins of translucent_brdf_common.glsl, statement by statement, for the passes' CPU kernels.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/render/light_records.hpp"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_kernel.hpp"
#include "brume/rhi/cpu_sampling.hpp"
#include "brume/translucent_brdf/translucent_brdf_passes.hpp"

namespace brume::translucent_brdf::kernel {

inline constexpr float kPi = 3.14159265358979f;

inline glm::vec4 vec(const rhi::Float4& v) { return {v[0], v[1], v[2], v[3]}; }
inline rhi::Float4 arr(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }

// GLSL normalize / inversesqrt: v * (1 / sqrt(dot(v, v))).
inline glm::vec3 normalize(const glm::vec3& v) { return v * (1.0f / std::sqrt(glm::dot(v, v))); }

// The pass block (a copy: the bound bytes carry no alignment guarantee for glm types).
inline TranslucentBrdfBlock block_of(const rhi::KernelBindings& b) {
  return b.uniform<TranslucentBrdfBlock>(BRUME_UBO_PASS);
}

inline glm::vec4 tex(const rhi::KernelBindings& b, int slot, glm::vec2 uv) {
  return vec(rhi::sample(b, static_cast<std::uint32_t>(slot), uv.x, uv.y));
}

// render_common.glsl's brume_world_from_depth.
inline glm::vec3 world_from_depth(const render::CameraBlock& cam, glm::vec2 uv, float depth) {
  const glm::vec4 ndc(uv.x * 2.0f - 1.0f, uv.y * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
  const glm::vec4 w = cam.inv_view_proj * ndc;
  return glm::vec3(w) / w.w;
}

inline int material(const TranslucentBrdfBlock& blk, float surface_id) {
  const int m = render::translucent_index_of(surface_id);
  return m < blk.info.x ? m : -1;
}

inline bool owned(const TranslucentBrdfBlock& blk, const glm::vec3& p) {
  for (int i = 0; i < blk.flags.x; ++i) {
    const glm::vec3 lo(blk.lpv_min[i]), hi(blk.lpv_max[i]);
    if (p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z) return false;
  }
  return true;
}

inline float fresnel_t(float eta, float cos_i) {
  const float c = std::clamp(cos_i, 0.0f, 1.0f);
  const float sin_t2 = (1.0f - c * c) / (eta * eta);
  const float cos_t = std::sqrt(std::max(1.0f - sin_t2, 0.0f));
  const float rs = (c - eta * cos_t) / (c + eta * cos_t);
  const float rp = (eta * c - cos_t) / (eta * c + cos_t);
  return 1.0f - 0.5f * (rs * rs + rp * rp);
}

inline glm::vec3 refract_inward(const glm::vec3& w, const glm::vec3& n, float eta) {
  const float c = glm::dot(w, n);
  const float sin_t2 = std::max(1.0f - c * c, 0.0f) / (eta * eta);
  const float cos_t = std::sqrt(std::max(1.0f - sin_t2, 0.0f));
  return -(w - c * n) / eta - cos_t * n;
}

inline float rd(const TranslucentBrdfBlock& blk, int m, int c, float r) {
  const auto mi = static_cast<std::size_t>(m);
  const float zr = blk.zr[mi][c];
  const float zv = blk.zv[mi][c];
  const float s = blk.sigma_tr_fdr[mi][c];
  const float dr = std::sqrt(r * r + zr * zr);
  const float dv = std::sqrt(r * r + zv * zv);
  const float real = zr * (s * dr + 1.0f) * std::exp(-s * dr) / (dr * dr * dr);
  const float virt = zv * (s * dv + 1.0f) * std::exp(-s * dv) / (dv * dv * dv);
  return blk.alpha_prime[mi][c] / (4.0f * kPi) * (real + virt);
}

// tbrdf_light_irradiance; `shadow` is render::shadow_visibility over the bindings.
template <class Shadow>
glm::vec3 light_irradiance(const TranslucentBrdfBlock& blk, const render::LightRecord& light, const glm::vec3& p,
                           const glm::vec3& n, glm::vec3& l, const Shadow& shadow) {
  if (static_cast<int>(light.direction_type.w) == BRUME_LIGHT_DIRECTIONAL) {
    l = -glm::vec3(light.direction_type);
    float e = 1.0f;
    if (blk.flags.y != 0) e = shadow(static_cast<int>(light.intensity_shadow.a), p, n);
    return glm::vec3(light.intensity_shadow) * e;
  }
  float d2 = 0.0f;
  float e = render::light_falloff(light, p, l, d2);
  if (blk.flags.y != 0) e *= shadow(static_cast<int>(light.intensity_shadow.a), p, n);
  return glm::vec3(light.intensity_shadow) * e;
}

inline glm::vec3 sky_irradiance(const TranslucentBrdfBlock& blk, const glm::vec3& n) {
  const float c = std::clamp(n.y, -1.0f, 1.0f);
  const float a = std::acos(c);
  const float s = std::sqrt(std::max(1.0f - c * c, 0.0f));
  const glm::vec3 h(blk.sky_horizon), z(blk.sky_zenith);
  return kPi * h + (z - h) * ((2.0f / 3.0f) * ((kPi - a) * c + s));
}

// tbrdf_cube_face_psa.
inline float cube_face_psa(int f, const glm::vec3& n) {
  const int a = f / 2;
  glm::vec3 c(0.0f), u(0.0f), v(0.0f);
  c[a] = f % 2 == 0 ? 1.0f : -1.0f;
  u[(a + 1) % 3] = 1.0f;
  v[(a + 2) % 3] = 1.0f;
  const glm::vec3 quad[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
  glm::vec3 poly[8];
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 p = quad[i], q = quad[(i + 1) % 4];
    const float dp = glm::dot(n, p), dq = glm::dot(n, q);
    if (dp >= 0.0f) poly[count++] = p;
    if ((dp >= 0.0f) != (dq >= 0.0f)) poly[count++] = p + (q - p) * (dp / (dp - dq));
  }
  float sum = 0.0f;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 p = normalize(poly[i]), q = normalize(poly[(i + 1) % count]);
    const glm::vec3 x = glm::cross(p, q);
    const float len = glm::length(x);
    if (len <= 1e-7f) continue;
    sum += std::acos(std::clamp(glm::dot(p, q), -1.0f, 1.0f)) * glm::dot(n, x / len);
  }
  return 0.5f * std::abs(sum);
}

// tbrdf_cube_face_vector.
inline glm::vec3 cube_face_vector(int f, const glm::vec3& n) {
  const int a = f / 2;
  glm::vec3 c(0.0f), u(0.0f), v(0.0f);
  c[a] = f % 2 == 0 ? 1.0f : -1.0f;
  u[(a + 1) % 3] = 1.0f;
  v[(a + 2) % 3] = 1.0f;
  const glm::vec3 quad[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
  glm::vec3 poly[8];
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 p = quad[i], q = quad[(i + 1) % 4];
    const float dp = glm::dot(n, p), dq = glm::dot(n, q);
    if (dp >= 0.0f) poly[count++] = p;
    if ((dp >= 0.0f) != (dq >= 0.0f)) poly[count++] = p + (q - p) * (dp / (dp - dq));
  }
  glm::vec3 sum(0.0f);
  for (int i = 0; i < count; ++i) {
    const glm::vec3 p = normalize(poly[i]), q = normalize(poly[(i + 1) % count]);
    const glm::vec3 x = glm::cross(p, q);
    const float len = glm::length(x);
    if (len <= 1e-7f) continue;
    sum += std::acos(std::clamp(glm::dot(p, q), -1.0f, 1.0f)) * (x / len);
  }
  sum *= 0.5f;
  return glm::dot(n, sum) < 0.0f ? -sum : sum;
}

// tbrdf_ambient_irradiance.
inline glm::vec3 ambient_irradiance(const TranslucentBrdfBlock& blk, const glm::vec3& n) {
  if (blk.box.x == 0) return sky_irradiance(blk, n);
  glm::vec3 e(0.0f);
  for (int f = 0; f < BRUME_TBRDF_CUBE_FACES; ++f)
    e += glm::vec3(blk.box_radiance[static_cast<std::size_t>(f)]) * cube_face_psa(f, n);
  return e;
}

// tbrdf_neighbour.
inline bool neighbour(const rhi::KernelBindings& b, const render::CameraBlock& cam, const glm::vec3& q,
                      const glm::vec3& n, int m, float reject, glm::vec2& uv, glm::vec3& x) {
  const glm::vec4 clip = cam.view_proj * glm::vec4(q, 1.0f);
  if (clip.w <= 0.0f) return false;
  const glm::vec2 vp(cam.viewport.x, cam.viewport.y);
  const glm::vec2 s = (glm::vec2(clip.x, clip.y) / clip.w * 0.5f + 0.5f) * vp;
  if (s.x < 0.0f || s.y < 0.0f || s.x >= vp.x || s.y >= vp.y) return false;
  uv = (glm::vec2(std::floor(s.x), std::floor(s.y)) + 0.5f) / vp;
  const glm::vec4 nk = tex(b, BRUME_TEX_GBUFFER_NORMAL, uv);
  if (render::translucent_index_of(nk.w) != m) return false;
  if (glm::dot(normalize(glm::vec3(nk)), n) < static_cast<float>(BRUME_TBRDF_NORMAL_REJECT_COS)) return false;
  const glm::vec3 nx = normalize(glm::vec3(nk));
  const glm::vec3 xc = world_from_depth(cam, uv, tex(b, BRUME_TEX_GBUFFER_DEPTH, uv).x);
  const glm::vec3 eye(cam.camera_pos);
  const glm::vec3 ray = world_from_depth(cam, s / vp, 1.0f) - eye;
  const float cr = glm::dot(nx, ray);
  x = std::abs(cr) > 1e-6f * glm::length(ray) ? eye + ray * (glm::dot(nx, xc - eye) / cr) : xc;
  const glm::vec3 dq = x - q;
  return glm::dot(dq, dq) <= reject * reject;
}

// tbrdf_back_point.
inline bool back_point(const rhi::KernelBindings& b, const render::CameraBlock& cam, int slot, glm::vec2 uv, glm::vec3& x) {
  const float z = tex(b, slot, uv).x;
  x = world_from_depth(cam, uv, z);
  return z < 1.0f;
}

// tbrdf_back_normal.
inline glm::vec3 back_normal(const rhi::KernelBindings& b, const render::CameraBlock& cam, int slot, glm::vec2 uv,
                             const glm::vec3& xb) {
  const glm::vec2 texel(1.0f / cam.viewport.x, 1.0f / cam.viewport.y);
  const glm::vec3 away = normalize(xb - glm::vec3(cam.camera_pos));
  glm::vec3 xp, xm, yp, ym;
  const bool bxp = back_point(b, cam, slot, uv + glm::vec2(texel.x, 0.0f), xp);
  const bool bxm = back_point(b, cam, slot, uv - glm::vec2(texel.x, 0.0f), xm);
  const bool byp = back_point(b, cam, slot, uv + glm::vec2(0.0f, texel.y), yp);
  const bool bym = back_point(b, cam, slot, uv - glm::vec2(0.0f, texel.y), ym);
  if (!(bxp || bxm) || !(byp || bym)) return away;
  const glm::vec3 dx = bxp && (!bxm || glm::length(xp - xb) <= glm::length(xb - xm)) ? xp - xb : xb - xm;
  const glm::vec3 dy = byp && (!bym || glm::length(yp - xb) <= glm::length(xb - ym)) ? yp - xb : xb - ym;
  const glm::vec3 c = glm::cross(dx, dy);
  const float len = glm::length(c);
  if (!(len > 0.0f)) return away;
  const glm::vec3 nb = c / len;
  return glm::dot(nb, away) < 0.0f ? -nb : nb;
}

// tbrdf_lcr.
inline glm::vec3 lcr(const TranslucentBrdfBlock& blk, int m, float cos_o, float cos_back, float d, const glm::vec3& e_back) {
  const auto mi = static_cast<std::size_t>(m);
  const float eta = blk.sigma_a_eta[mi].w;
  const glm::vec3 zr(blk.zr[mi]);
  const glm::vec3 atten(std::exp(-d / zr.x), std::exp(-d / zr.y), std::exp(-d / zr.z));
  return (fresnel_t(eta, cos_back) * fresnel_t(eta, cos_o) / kPi) * atten * e_back;
}

inline void tangents(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
  const glm::vec3 a = std::abs(n.y) < 0.999f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
  t = normalize(glm::cross(a, n));
  b = glm::cross(n, t);
}

}  // namespace brume::translucent_brdf::kernel

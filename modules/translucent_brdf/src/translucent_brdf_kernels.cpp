// The translucent-brdf passes' CPU kernels: each GLSL main() of shaders/ in C++ float, in the same order.
#include "translucent_brdf_kernels.hpp"

#include "brume/render/shader_bindings.h"
#include "shadow_sampling.hpp"
#include "translucent_brdf_kernel_math.hpp"

namespace brume::translucent_brdf {
namespace {

using namespace kernel;

struct Pixel {
  glm::vec2 uv;
  glm::vec4 n4;
  int m;
  glm::vec3 p;
};

Pixel pixel(const rhi::KernelBindings& b, const TranslucentBrdfBlock& blk, const render::CameraBlock& cam,
            const rhi::FragmentInput& in) {
  Pixel px;
  px.uv = {in.varyings[0][0], in.varyings[0][1]};
  px.n4 = tex(b, BRUME_TEX_GBUFFER_NORMAL, px.uv);
  px.m = material(blk, px.n4.w);
  px.p = world_from_depth(cam, px.uv, tex(b, BRUME_TEX_GBUFFER_DEPTH, px.uv).x);
  return px;
}

// Calls f(light) for every light of the pixel's tile, then every directional light (lighting.frag's order).
template <class F>
void for_each_light(const rhi::KernelBindings& b, const rhi::FragmentInput& in, const F& f) {
  const render::LightBufferView lights(b);
  const render::LightGridView grid(b);
  const std::uint32_t tile = grid.tile(in.x, in.y);
  const std::uint32_t count = grid.count(tile);
  for (std::uint32_t k = 0; k < count; ++k) f(lights.light(grid.light(tile, k)));
  for (int i = lights.first_directional(); i < lights.total(); ++i) f(lights.light(i));
}

auto shadow_of(const rhi::KernelBindings& b) {
  return [&b](int index, const glm::vec3& p, const glm::vec3& n) {
    return index < 0 ? 1.0f : render::shadow_visibility(b, index, p, n);
  };
}

glm::vec3 lss_light(const rhi::KernelBindings& b, const render::CameraBlock& cam, const TranslucentBrdfBlock& blk,
                    int m, const glm::vec3& p, const glm::vec3& n, const glm::vec3& to_eye, const glm::vec3& l,
                    const glm::vec3& l_brdf, const glm::vec3& t, const glm::vec3& bt) {
  const auto mi = static_cast<std::size_t>(m);
  const float eta = blk.sigma_a_eta[mi].w;
  const glm::vec3 wo = refract_inward(to_eye, n, eta);
  const glm::vec3 wi = refract_inward(l, n, eta);
  const float cos_ratio = std::abs(glm::dot(n, wo)) / std::max(std::abs(glm::dot(n, wi)), 1e-6f);
  const float bb = glm::dot(wo, wi);
  const float denom = 1.0f - bb * bb;
  const glm::vec3 sigma_s(blk.sigma_s_g[mi]);
  const glm::vec3 sigma_t = sigma_s + glm::vec3(blk.sigma_a_eta[mi]);
  const glm::vec3 gain = 2.0f * (sigma_s * static_cast<float>(BRUME_TBRDF_LSS_LENGTH_M)) * (sigma_s / sigma_t);
  const int samples = blk.info.y;
  glm::vec3 sum(0.0f);
  for (int c = 0; c < 3; ++c) {
    const float sigma_tc = sigma_t[c] * (1.0f + cos_ratio);
    const float reject_base = blk.zr[mi][c];
    for (int k = 0; k < samples; ++k) {
      const float r = blk.radii[mi * BRUME_TBRDF_MAX_SAMPLES + static_cast<std::size_t>(k)][c];
      const float a = static_cast<float>(k) * static_cast<float>(BRUME_TBRDF_GOLDEN_ANGLE);
      const glm::vec3 q = p + r * (std::cos(a) * t + std::sin(a) * bt);
      glm::vec2 uv;
      glm::vec3 x;
      if (!neighbour(b, cam, q, n, m, static_cast<float>(BRUME_TBRDF_DEPTH_REJECT) * (r + reject_base), uv, x)) continue;
      const glm::vec3 w0 = p - x;
      const float dd = glm::dot(wo, w0), ee = glm::dot(wi, w0);
      const float s = std::max(denom > 1e-12f ? (bb * ee - dd) / denom : -dd, 0.0f);
      sum[c] += s > 0.0f ? std::exp(-sigma_tc * s) : 1.0f;
    }
  }
  return gain * l_brdf * sum / static_cast<float>(samples);
}

bool view_reads_lcr(int view) { return view == BRUME_TBRDF_VIEW_TRANSMISSION || view == BRUME_TBRDF_VIEW_THICKNESS; }

glm::vec3 ray(const render::CameraBlock& cam, glm::vec2 uv) {
  return world_from_depth(cam, uv, 1.0f) - glm::vec3(cam.camera_pos);
}

}  // namespace

rhi::CpuFragmentKernel irradiance_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const TranslucentBrdfBlock blk = block_of(b);
    const auto cam = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const Pixel px = pixel(b, blk, cam, in);
    if (px.m < 0) {
      out.colors[0] = {0.0f, 0.0f, 0.0f, 0.0f};
      return;
    }
    const glm::vec3 n = normalize(glm::vec3(px.n4));
    const float eta = blk.sigma_a_eta[static_cast<std::size_t>(px.m)].w;
    glm::vec3 e(0.0f);
    const auto shadow = shadow_of(b);
    for_each_light(b, in, [&](const render::LightRecord& light) {
      glm::vec3 l;
      const glm::vec3 el = light_irradiance(blk, light, px.p, n, l, shadow);
      const float c = glm::dot(n, l);
      if (c > 0.0f) e += el * (c * fresnel_t(eta, c));
    });
    if (blk.flags.z != 0) e += ambient_irradiance(blk, n) * fresnel_t(eta, 1.0f);
    out.colors[0] = {e.x, e.y, e.z, 1.0f};
  };
}

rhi::CpuFragmentKernel single_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const TranslucentBrdfBlock blk = block_of(b);
    const auto cam = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const Pixel px = pixel(b, blk, cam, in);
    if (px.m < 0 || !owned(blk, px.p)) {
      out.colors[0] = {0.0f, 0.0f, 0.0f, 0.0f};
      return;
    }
    const glm::vec3 n = normalize(glm::vec3(px.n4));
    const glm::vec3 kd(tex(b, BRUME_TEX_GBUFFER_ALBEDO, px.uv));
    const glm::vec4 ks_n = tex(b, BRUME_TEX_GBUFFER_SPECULAR, px.uv);
    const glm::vec3 to_eye = normalize(glm::vec3(cam.camera_pos) - px.p);
    const glm::vec3 i = -to_eye;
    const glm::vec3 r = i - 2.0f * glm::dot(n, i) * n;  // reflect(-to_eye, n)
    glm::vec3 t, bt;
    tangents(n, t, bt);
    glm::vec3 lss(0.0f);
    const auto shadow = shadow_of(b);
    for_each_light(b, in, [&](const render::LightRecord& light) {
      glm::vec3 l;
      const glm::vec3 el = light_irradiance(blk, light, px.p, n, l, shadow);
      const float cos_s = glm::dot(n, l);
      if (cos_s <= 0.0f) return;
      const glm::vec3 l_brdf =
          el * (kd * cos_s + glm::vec3(ks_n) * std::pow(std::max(glm::dot(r, l), 0.0f), std::max(ks_n.a, 1.0f)));
      lss += lss_light(b, cam, blk, px.m, px.p, n, to_eye, l, l_brdf, t, bt);
    });
    if (blk.flags.z != 0 && blk.box.x != 0) {
      for (int f = 0; f < BRUME_TBRDF_CUBE_FACES; ++f) {
        const glm::vec3 fv = cube_face_vector(f, n);
        const float len = glm::length(fv);
        if (len <= 1e-7f) continue;
        const glm::vec3 l = fv / len;
        const float cos_s = glm::dot(n, l);
        if (cos_s <= 0.0f) continue;
        const glm::vec3 el = glm::vec3(blk.box_radiance[static_cast<std::size_t>(f)]) * len;
        const glm::vec3 l_brdf =
            el * (kd * cos_s + glm::vec3(ks_n) * std::pow(std::max(glm::dot(r, l), 0.0f), std::max(ks_n.a, 1.0f)));
        lss += lss_light(b, cam, blk, px.m, px.p, n, to_eye, l, l_brdf, t, bt);
      }
    }
    out.colors[0] = {lss.x, lss.y, lss.z, 1.0f};
  };
}

rhi::CpuFragmentKernel multiple_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const TranslucentBrdfBlock blk = block_of(b);
    const auto cam = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const Pixel px = pixel(b, blk, cam, in);
    if (px.m < 0 || !owned(blk, px.p)) {
      out.colors[0] = {0.0f, 0.0f, 0.0f, 0.0f};
      return;
    }
    const int m = px.m;
    const auto mi = static_cast<std::size_t>(m);
    const glm::vec3 n = normalize(glm::vec3(px.n4));
    const glm::vec3 to_eye = normalize(glm::vec3(cam.camera_pos) - px.p);
    const float eta = blk.sigma_a_eta[mi].w;
    glm::vec3 sum(0.0f);
    if (blk.info.w == BRUME_TBRDF_GATHER_NAIVE) {
      const glm::vec2 texel(1.0f / cam.viewport.x, 1.0f / cam.viewport.y);
      const glm::vec3 eye(cam.camera_pos);
      const int radius = blk.flags.w;
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          const glm::vec2 uv = px.uv + glm::vec2(static_cast<float>(dx), static_cast<float>(dy)) * texel;
          if (uv.x < 0.0f || uv.y < 0.0f || uv.x > 1.0f || uv.y > 1.0f) continue;
          const glm::vec4 nk4 = tex(b, BRUME_TEX_GBUFFER_NORMAL, uv);
          if (render::translucent_index_of(nk4.w) != m) continue;
          const glm::vec3 nk = normalize(glm::vec3(nk4));
          if (glm::dot(nk, n) < static_cast<float>(BRUME_TBRDF_NORMAL_REJECT_COS)) continue;
          const glm::vec3 x = world_from_depth(cam, uv, tex(b, BRUME_TEX_GBUFFER_DEPTH, uv).x);
          const float d = glm::length(x - px.p);
          if (std::abs(glm::dot(x - px.p, n)) > static_cast<float>(BRUME_TBRDF_DEPTH_REJECT) * (d + blk.zr[mi].x))
            continue;
          const glm::vec3 r0 = ray(cam, uv);
          const glm::vec3 r1 = ray(cam, uv + glm::vec2(texel.x, 0.0f));
          const glm::vec3 r2 = ray(cam, uv + glm::vec2(0.0f, texel.y));
          const float h = glm::dot(nk, x - eye);
          const float c0 = glm::dot(nk, r0), c1 = glm::dot(nk, r1), c2 = glm::dot(nk, r2);
          if (c0 * h <= 0.0f || c1 * h <= 0.0f || c2 * h <= 0.0f) continue;
          const glm::vec3 a0 = r0 * (h / c0);
          const float area = glm::length(glm::cross(r1 * (h / c1) - a0, r2 * (h / c2) - a0));
          const glm::vec3 e(tex(b, BRUME_TEX_MODULE_FIRST, uv));
          for (int c = 0; c < 3; ++c) sum[c] += rd(blk, m, c, d) * e[c] * area;
        }
      }
    } else {
      glm::vec3 t, bt;
      tangents(n, t, bt);
      const int samples = blk.info.y;
      for (int c = 0; c < 3; ++c) {
        const float rd_total = blk.rd_total[mi][c];
        const float reject_base = blk.zr[mi][c];
        for (int k = 0; k < samples; ++k) {
          const float r = blk.radii[mi * BRUME_TBRDF_MAX_SAMPLES + static_cast<std::size_t>(k)][c];
          const float a = static_cast<float>(k) * static_cast<float>(BRUME_TBRDF_GOLDEN_ANGLE);
          const glm::vec3 q = px.p + r * (std::cos(a) * t + std::sin(a) * bt);
          glm::vec2 uv;
          glm::vec3 x;
          if (!neighbour(b, cam, q, n, m, static_cast<float>(BRUME_TBRDF_DEPTH_REJECT) * (r + reject_base), uv, x))
            continue;
          const float d = glm::length(x - px.p);
          sum[c] += rd(blk, m, c, d) * tex(b, BRUME_TEX_MODULE_FIRST, uv)[c] * (rd_total / rd(blk, m, c, r));
        }
      }
      sum /= static_cast<float>(samples);
    }
    const glm::vec3 lsm = sum * (fresnel_t(eta, glm::dot(n, to_eye)) / kPi);
    out.colors[0] = {lsm.x, lsm.y, lsm.z, 1.0f};
  };
}

rhi::CpuFragmentKernel transmission_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const TranslucentBrdfBlock blk = block_of(b);
    const auto cam = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const Pixel px = pixel(b, blk, cam, in);
    glm::vec3 xb;
    if (px.m < 0 || !owned(blk, px.p) || !back_point(b, cam, BRUME_TEX_MODULE_FIRST, px.uv, xb)) {
      out.colors[0] = {0.0f, 0.0f, 0.0f, 0.0f};
      return;
    }
    const glm::vec3 n = normalize(glm::vec3(px.n4));
    const glm::vec3 eye(cam.camera_pos);
    const float cos_o = glm::dot(n, normalize(eye - px.p));
    const float d = std::max(glm::dot(xb - px.p, normalize(px.p - eye)), 0.0f);
    const glm::vec3 nb = back_normal(b, cam, BRUME_TEX_MODULE_FIRST, px.uv, xb);
    glm::vec3 sum(0.0f);
    const auto shadow = shadow_of(b);
    for_each_light(b, in, [&](const render::LightRecord& light) {
      glm::vec3 l;
      const glm::vec3 e = light_irradiance(blk, light, xb, nb, l, shadow);
      const float cos_back = glm::dot(nb, l);
      if (cos_back > 0.0f) sum += lcr(blk, px.m, cos_o, cos_back, d, e);
    });
    out.colors[0] = {sum.x, sum.y, sum.z, d};
  };
}

rhi::CpuFragmentKernel compose_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const TranslucentBrdfBlock blk = block_of(b);
    const auto cam = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const glm::vec2 uv(in.varyings[0][0], in.varyings[0][1]);
    const glm::vec4 core = tex(b, BRUME_TEX_SCENE_COLOR, uv);
    const Pixel px = pixel(b, blk, cam, in);
    if (px.m < 0 || !owned(blk, px.p)) {
      out.colors[0] = arr(core);
      return;
    }
    const glm::vec3 lss(tex(b, BRUME_TEX_MODULE_FIRST + 1, uv));
    const glm::vec3 lsm(tex(b, BRUME_TEX_MODULE_FIRST + 2, uv));
    const glm::vec4 lcr4 = blk.lambda.z > 0.0f || view_reads_lcr(blk.info.z) ? tex(b, BRUME_TEX_MODULE_FIRST + 3, uv)
                                                                            : glm::vec4(0.0f);
    glm::vec3 c;
    const int view = blk.info.z;
    if (view == BRUME_TBRDF_VIEW_PHONG) c = glm::vec3(core);
    else if (view == BRUME_TBRDF_VIEW_SINGLE) c = lss;
    else if (view == BRUME_TBRDF_VIEW_MULTIPLE) c = lsm;
    else if (view == BRUME_TBRDF_VIEW_IRRADIANCE) c = glm::vec3(tex(b, BRUME_TEX_MODULE_FIRST, uv)) / kPi;
    else if (view == BRUME_TBRDF_VIEW_TRANSMISSION) c = glm::vec3(lcr4);
    else if (view == BRUME_TBRDF_VIEW_THICKNESS) c = glm::vec3(lcr4.w * static_cast<float>(BRUME_TBRDF_THICKNESS_VIEW_PER_M));
    else {
      c = blk.lambda.x * glm::vec3(core) + blk.lambda.y * (blk.lambda_sm.x * lss + blk.lambda_sm.y * lsm);
      if (blk.lambda.z > 0.0f) c += blk.lambda.z * glm::vec3(lcr4);
    }
    out.colors[0] = {c.x, c.y, c.z, core.w};
  };
}

}  // namespace brume::translucent_brdf

// The core passes' CPU twins: gbuffer.vert/.frag, lighting.frag and tonemap.frag in C++ float arithmetic.
#include "core_cpu_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "brume/render/light_records.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_sampling.hpp"
#include "shadow_sampling.hpp"

namespace brume::render::core_cpu {

namespace {

glm::vec4 vec(const rhi::Float4& v) { return {v[0], v[1], v[2], v[3]}; }
rhi::Float4 arr(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }

// GLSL normalize / inversesqrt: v * (1 / sqrt(dot(v, v))).
glm::vec3 normalize(const glm::vec3& v) { return v * (1.0f / std::sqrt(glm::dot(v, v))); }

// render_common.glsl's brume_world_from_depth.
glm::vec3 world_from_depth(const CameraBlock& cam, float u, float v, float depth) {
  const glm::vec4 ndc(u * 2.0f - 1.0f, v * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
  const glm::vec4 w = cam.inv_view_proj * ndc;
  return glm::vec3(w) / w.w;
}

// render_common.glsl's brume_view_dir.
glm::vec3 view_dir(const CameraBlock& cam, float u, float v) {
  return normalize(world_from_depth(cam, u, v, 1.0f) - glm::vec3(cam.camera_pos));
}

// lighting.frag's sky_radiance, sky_irradiance and phong.
glm::vec3 sky_radiance(const LightingBlock& block, const glm::vec3& dir) {
  const glm::vec3 h(block.sky_horizon), z(block.sky_zenith);
  const float t = std::max(dir.y, 0.0f);
  return h * (1.0f - t) + z * t;  // GLSL's mix(h, z, t) by its definition
}

glm::vec3 sky_irradiance(const LightingBlock& block, const glm::vec3& n) {
  constexpr float kPi = 3.14159265358979f;
  const float c = std::clamp(n.y, -1.0f, 1.0f);
  const float a = std::acos(c);
  const float s = std::sqrt(std::max(1.0f - c * c, 0.0f));
  const glm::vec3 h(block.sky_horizon), z(block.sky_zenith);
  return kPi * h + (z - h) * ((2.0f / 3.0f) * ((kPi - a) * c + s));
}

glm::vec3 phong(const glm::vec3& l, const glm::vec3& n, const glm::vec3& r, const glm::vec3& kd, const glm::vec4& ks_n) {
  const float cos_s = std::max(glm::dot(n, l), 0.0f);
  const float cos_r = std::max(glm::dot(r, l), 0.0f);
  return kd * cos_s + glm::vec3(ks_n) * std::pow(cos_r, std::max(ks_n.a, 1.0f));
}

glm::vec3 exp3(const glm::vec3& v) { return {std::exp(v.x), std::exp(v.y), std::exp(v.z)}; }

// brume_shadow_visibility: 1 without a map (it needs no shadow bindings then).
float shadow(const rhi::KernelBindings& b, const LightRecord& light, const glm::vec3& p, const glm::vec3& n) {
  const int index = static_cast<int>(light.intensity_shadow.a);
  return index < 0 ? 1.0f : shadow_visibility(b, index, p, n);
}

rhi::Float4 texture(const rhi::KernelBindings& b, int slot, const rhi::FragmentInput& in) {
  return rhi::sample(b, static_cast<std::uint32_t>(slot), in.varyings[0][0], in.varyings[0][1]);
}

float aces_fit(float x) {
  // Narkowicz's fit of the ACES reference rendering transform.
  return std::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

float srgb_encode(float c) {
  // mix(c * 12.92, 1.055 * pow(c, 1/2.4) - 0.055, step(0.0031308, c)): step is 1 from the edge on.
  return c < 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

}  // namespace

rhi::CpuRasterStages gbuffer_stages() {
  rhi::CpuRasterStages s;
  s.vertex = [](const rhi::KernelBindings& b, const rhi::VertexInput& in, rhi::VertexOutput& out) {
    const auto cam = b.uniform<CameraBlock>(BRUME_UBO_CAMERA);
    const auto draw = b.uniform<DrawBlock>(BRUME_UBO_DRAW);
    const glm::vec3 a_position(in.attributes[0][0], in.attributes[0][1], in.attributes[0][2]);
    const glm::vec3 a_normal(in.attributes[1][0], in.attributes[1][1], in.attributes[1][2]);
    const glm::vec3 v_normal = glm::mat3(draw.normal_matrix) * a_normal;
    out.varyings[0] = {v_normal.x, v_normal.y, v_normal.z, 0.0f};
    out.position = arr(cam.view_proj * (draw.model * glm::vec4(a_position, 1.0f)));
  };
  s.fragment = [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const auto draw = b.uniform<DrawBlock>(BRUME_UBO_DRAW);
    glm::vec3 n = normalize(glm::vec3(in.varyings[0][0], in.varyings[0][1], in.varyings[0][2]));
    // Thin and open meshes are seen from both sides: shade the side facing the camera.
    if (!in.front_facing) n = -n;
    out.colors[0] = {n.x, n.y, n.z, draw.emission.w};
    out.colors[1] = {draw.kd.r, draw.kd.g, draw.kd.b, 1.0f};
    out.colors[2] = arr(draw.ks_n);
    out.colors[3] = arr(draw.emission);
  };
  s.varyings = 1;
  return s;
}

rhi::CpuFragmentKernel lighting_fragment() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const auto block = b.uniform<LightingBlock>(BRUME_UBO_PASS);
    const auto cam = b.uniform<CameraBlock>(BRUME_UBO_CAMERA);
    const glm::vec4 n4 = vec(texture(b, BRUME_TEX_GBUFFER_NORMAL, in));
    if (n4.w < 0.5f) {
      const glm::vec3 sky = block.sky_zenith.w > 0.5f
                                ? sky_radiance(block, view_dir(cam, in.varyings[0][0], in.varyings[0][1]))
                                : glm::vec3(0.0f);
      out.colors[0] = {sky.x, sky.y, sky.z, 1.0f};
      return;
    }
    const LightBufferView lights(b);
    const LightGridView grid(b);
    const glm::vec3 p =
        world_from_depth(cam, in.varyings[0][0], in.varyings[0][1], texture(b, BRUME_TEX_GBUFFER_DEPTH, in)[0]);
    const glm::vec3 n = normalize(glm::vec3(n4));
    const glm::vec3 kd = glm::vec3(vec(texture(b, BRUME_TEX_GBUFFER_ALBEDO, in)));
    const glm::vec4 ks_n = vec(texture(b, BRUME_TEX_GBUFFER_SPECULAR, in));
    const glm::vec3 to_eye = normalize(glm::vec3(cam.camera_pos) - p);
    const glm::vec3 i = -to_eye;
    const glm::vec3 r = i - 2.0f * glm::dot(n, i) * n;  // reflect(-to_eye, n)
    glm::vec3 color = glm::vec3(vec(texture(b, BRUME_TEX_GBUFFER_EMISSION, in)));
    if (block.sky_zenith.w > 0.5f) color += kd * sky_irradiance(block, n);
    const std::uint32_t tile = grid.tile(in.x, in.y);
    const std::uint32_t count = grid.count(tile);
    for (std::uint32_t k = 0; k < count; ++k) {
      const LightRecord light = lights.light(grid.light(tile, k));
      glm::vec3 l;
      float d2 = 0.0f;
      float e = light_falloff(light, p, l, d2);
      const float inv_d = 1.0f / std::sqrt(d2);
      if (block.flags.x != 0) e *= shadow(b, light, p, n);
      const glm::vec3 att = block.extinction.w > 0.5f ? exp3(-glm::vec3(block.extinction) * (d2 * inv_d)) : glm::vec3(1.0f);
      color += glm::vec3(light.intensity_shadow) * att * e * phong(l, n, r, kd, ks_n);
    }
    for (int k = lights.first_directional(); k < lights.total(); ++k) {
      const LightRecord light = lights.light(k);
      const glm::vec3 l = -glm::vec3(light.direction_type);
      float e = 1.0f;
      if (block.flags.x != 0) e = shadow(b, light, p, n);
      color += glm::vec3(light.intensity_shadow) * e * phong(l, n, r, kd, ks_n);
    }
    out.colors[0] = {color.x, color.y, color.z, 1.0f};
  };
}

rhi::CpuFragmentKernel tonemap_fragment() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const auto block = b.uniform<TonemapBlock>(BRUME_UBO_PASS);
    const rhi::Float4 c = texture(b, BRUME_TEX_SCENE_COLOR, in);
    for (std::size_t k = 0; k < 3; ++k) {
      const float hdr = std::max(c[k], 0.0f) * block.params.x;
      const float ldr = block.params.y > 0.5f ? aces_fit(hdr) : hdr / (1.0f + hdr);
      out.colors[0][k] = srgb_encode(ldr);
    }
    out.colors[0][3] = 1.0f;
  };
}

}  // namespace brume::render::core_cpu

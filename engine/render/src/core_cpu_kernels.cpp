// The core passes' CPU twins: gbuffer.vert/.frag, lighting.frag and tonemap.frag in C++ float arithmetic.
#include "core_cpu_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "brume/render/shader_bindings.h"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_sampling.hpp"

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
    out.colors[0] = {n.x, n.y, n.z, 1.0f};
    out.colors[1] = {draw.kd.r, draw.kd.g, draw.kd.b, 1.0f};
    out.colors[2] = arr(draw.ks_n);
    out.colors[3] = arr(draw.emission);
  };
  s.varyings = 1;
  return s;
}

rhi::CpuFragmentKernel lighting_fragment() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const glm::vec4 n4 = vec(texture(b, BRUME_TEX_GBUFFER_NORMAL, in));
    if (n4.w < 0.5f) {
      out.colors[0] = {0.0f, 0.0f, 0.0f, 1.0f};
      return;
    }
    const auto cam = b.uniform<CameraBlock>(BRUME_UBO_CAMERA);
    const auto lights = b.uniform<PointLightsBlock>(BRUME_UBO_LIGHTS);
    const glm::vec3 p =
        world_from_depth(cam, in.varyings[0][0], in.varyings[0][1], texture(b, BRUME_TEX_GBUFFER_DEPTH, in)[0]);
    const glm::vec3 n = normalize(glm::vec3(n4));
    const glm::vec3 kd = glm::vec3(vec(texture(b, BRUME_TEX_GBUFFER_ALBEDO, in)));
    const glm::vec4 ks_n = vec(texture(b, BRUME_TEX_GBUFFER_SPECULAR, in));
    const glm::vec3 to_eye = normalize(glm::vec3(cam.camera_pos) - p);
    const glm::vec3 i = -to_eye;
    const glm::vec3 r = i - 2.0f * glm::dot(n, i) * n;  // reflect(-to_eye, n)
    glm::vec3 color = glm::vec3(vec(texture(b, BRUME_TEX_GBUFFER_EMISSION, in)));
    for (int k = 0; k < lights.count.x; ++k) {
      const glm::vec3 to_light = glm::vec3(lights.position[k]) - p;
      const float d2 = std::max(glm::dot(to_light, to_light), 1e-8f);
      const glm::vec3 l = to_light * (1.0f / std::sqrt(d2));
      const float cos_s = std::max(glm::dot(n, l), 0.0f);
      const float cos_r = std::max(glm::dot(r, l), 0.0f);
      color += glm::vec3(lights.intensity[k]) / d2 * (kd * cos_s + glm::vec3(ks_n) * std::pow(cos_r, std::max(ks_n.a, 1.0f)));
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

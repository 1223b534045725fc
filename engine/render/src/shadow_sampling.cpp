// shadow_visibility: the shadow lookup of shadow_common.glsl, line for line, over host memory.
#include "shadow_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "brume/render/shader_bindings.h"
#include "brume/rhi/cpu_sampling.hpp"
#include "brume/rhi/types.hpp"

namespace brume::render {

int shadow_cube_face(glm::vec3 d) {
  const glm::vec3 a = glm::abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0f ? 0 : 1;
  if (a.y >= a.z) return d.y >= 0.0f ? 2 : 3;
  return d.z >= 0.0f ? 4 : 5;
}

float shadow_pcf(const ShadowRecord& record, const rhi::KernelImage& maps, const rhi::SamplerDesc& sampler, int face,
                 glm::vec4 clip) {
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  if (clip.w <= 0.0f || std::abs(ndc.x) > 1.0f || std::abs(ndc.y) > 1.0f || ndc.z > 1.0f) return 1.0f;
  const glm::vec4 extent = record.extent;
  const ShadowTile tile = shadow_tile(record, face);
  const glm::vec2 origin = tile.origin_uv;
  const auto layer = tile.layer;
  const glm::vec2 uv = origin + (glm::vec2(ndc) * 0.5f + 0.5f) * extent.y;
  const float reference = ndc.z * 0.5f + 0.5f;
  const glm::vec2 lo = origin + glm::vec2(0.5f * extent.z);
  const glm::vec2 hi = origin + glm::vec2((extent.x - 0.5f) * extent.z);
  float sum = 0.0f;
  for (int dy = -BRUME_SHADOW_PCF_RADIUS; dy <= BRUME_SHADOW_PCF_RADIUS; ++dy) {
    for (int dx = -BRUME_SHADOW_PCF_RADIUS; dx <= BRUME_SHADOW_PCF_RADIUS; ++dx) {
      const glm::vec2 t = glm::clamp(uv + glm::vec2(static_cast<float>(dx), static_cast<float>(dy)) * extent.z, lo, hi);
      sum += rhi::sample_compare(maps, sampler, t.x, t.y, layer, reference);
    }
  }
  constexpr float kTaps = static_cast<float>((2 * BRUME_SHADOW_PCF_RADIUS + 1) * (2 * BRUME_SHADOW_PCF_RADIUS + 1));
  return sum / kTaps;
}

float shadow_visibility(std::span<const ShadowRecord> records, const rhi::KernelImage& maps,
                        const rhi::SamplerDesc& sampler, int shadow_index, glm::vec3 p_world, glm::vec3 n_world) {
  if (shadow_index < 0) return 1.0f;
  const ShadowRecord& r = records[static_cast<std::size_t>(shadow_index)];
  const glm::ivec4 info = r.info;
  const glm::vec4 light = r.light;
  const glm::vec4 bias = r.bias;
  if (info.y == BRUME_SHADOW_DIRECTIONAL) {
    const glm::vec3 to_light = glm::vec3(light);
    for (int c = 0; c < info.z; ++c) {
      const float texel = r.texel_m[c];
      const glm::vec3 q = p_world + n_world * (bias.x * texel) + to_light * (bias.y * texel);
      const glm::vec4 clip = r.view_proj[c] * glm::vec4(q, 1.0f);
      const float margin = 1.0f - static_cast<float>(BRUME_SHADOW_PCF_RADIUS + 1) * 2.0f / r.extent.x;
      if (std::abs(clip.x) <= margin * clip.w && std::abs(clip.y) <= margin * clip.w)
        return shadow_pcf(r, maps, sampler, c, clip);
    }
    return 1.0f;
  }
  const glm::vec3 to_light = glm::normalize(glm::vec3(light) - p_world);
  int face = info.z == BRUME_SHADOW_CUBE_FACES ? shadow_cube_face(p_world - glm::vec3(light)) : 0;
  const float texel = r.texel_m.x * (r.view_proj[face] * glm::vec4(p_world, 1.0f)).w;
  const glm::vec3 q = p_world + n_world * (bias.x * texel) + to_light * (bias.y * texel);
  if (info.z == BRUME_SHADOW_CUBE_FACES) face = shadow_cube_face(q - glm::vec3(light));
  return shadow_pcf(r, maps, sampler, face, r.view_proj[face] * glm::vec4(q, 1.0f));
}

float shadow_visibility(const rhi::KernelBindings& bindings, int shadow_index, glm::vec3 p_world, glm::vec3 n_world) {
  if (shadow_index < 0) return 1.0f;
  const auto records = bindings.storage<const ShadowRecord>(BRUME_SSBO_SHADOW_RECORDS);
  BRUME_ASSERT(static_cast<std::size_t>(shadow_index) < records.size(), "shadow_visibility: shadow index past the records bound");
  const rhi::SamplerDesc* sampler = bindings.samplers[BRUME_TEX_SHADOW_MAPS];
  BRUME_ASSERT(sampler != nullptr && sampler->compare, "shadow_visibility: no comparison sampler at BRUME_TEX_SHADOW_MAPS");
  return shadow_visibility(records, bindings.texture(BRUME_TEX_SHADOW_MAPS), *sampler, shadow_index, p_world, n_world);
}

}  // namespace brume::render

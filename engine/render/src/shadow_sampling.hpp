// The C++ twin of shadow_common.glsl for CPU kernels: shadow_visibility() over the bound ShadowMaps.
//
// Reads the ShadowRecord array at storage slot BRUME_SSBO_SHADOW_RECORDS and the depth array
// with its comparison sampler at texture slot BRUME_TEX_SHADOW_MAPS, exactly as the GLSL does:
// the same offsets, cube-face rule, cascade choice, tile, clamp and (2R+1)^2 taps of rhi::sample_compare
// (GL's 2x2 comparison filter), in the same order.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>

#include "brume/render/shadow_maps.hpp"
#include "brume/rhi/cpu_kernel.hpp"

namespace brume::render {

// brume_shadow_cube_face: the major axis of d, ties to x before y before z (+X -X +Y -Y +Z -Z).
[[nodiscard]] int shadow_cube_face(glm::vec3 d);


// brume_shadow_pcf over an explicit record and depth image (the comparison sampler's settings).
[[nodiscard]] float shadow_pcf(const ShadowRecord& record, const rhi::KernelImage& maps,
                               const rhi::SamplerDesc& sampler, int face, glm::vec4 clip);

// brume_shadow_visibility with the records and maps given directly (tests, tools).
[[nodiscard]] float shadow_visibility(std::span<const ShadowRecord> records, const rhi::KernelImage& maps,
                                      const rhi::SamplerDesc& sampler, int shadow_index, glm::vec3 p_world,
                                      glm::vec3 n_world);

// brume_shadow_visibility(shadow_index, p, n) with the bindings a CPU fragment kernel sees.
[[nodiscard]] float shadow_visibility(const rhi::KernelBindings& bindings, int shadow_index, glm::vec3 p_world,
                                      glm::vec3 n_world);

}  // namespace brume::render

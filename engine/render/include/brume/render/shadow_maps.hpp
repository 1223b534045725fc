// ShadowMaps: the frame's shadow maps on the blackboard ("shadow-maps"), and the per-shadow record shaders read.
//
// Which lights get a map: every light whose `shadow.enabled` is set, in FrameView order (point
// lights, then spot lights, then directional lights); shadow index k is the k-th of them. The
// lighting pass fills its light record's shadow index from shadow_indices().
//
// Storage: one depth32f 2-D array for the frame, `size` x `size` texels per layer, where `size`
// is the largest resolution asked for. A map has one square face per cube face or cascade (point
// light: six, +X -X +Y -Y +Z -Z; spot light: one, or six when its cone is wider than a
// perspective map covers well, see kSpotCubeCosOuter; directional light: BRUME_SHADOW_CASCADES,
// near to far). Faces of resolution r are tiles of a (size / r)^2 grid on layers of their own
// (largest resolution first), filled row by row, bottom row first; unused tiles hold 1 (the far
// plane: lit). shadow_tile() below and brume_shadow_tile() (GLSL) give a face's layer
// and tile, face f of a map being tile info.w + f from layer extent.w on. A texel holds the window depth in [0, 1]
// (GL's default depth range) of the nearest caster along the texel's light ray under that face's
// view_proj: world point = inverse(view_proj) * (2 uv - 1, 2 depth - 1, 1), divided by w, with
// uv = (texel + 0.5) / r. Perspective maps (point, spot) have near plane bias.z and far plane
// bias.w metres from the light; orthographic cascades are linear in depth along the light.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string_view>
#include <vector>

#include "brume/graph/resource_handle.hpp"
#include "brume/render/shadow_constants.h"

namespace brume::render {

// The std430 record of one shadow (shadow_common.glsl's BrumeShadowRecord), one per shadow index.
struct ShadowRecord {
  // World -> the map's clip space, per face (cube: +X -X +Y -Y +Z -Z) or cascade (near to far);
  // unused entries are identity.
  glm::mat4 view_proj[BRUME_SHADOW_MAX_FACES];
  // Point/spot: xyz light position (m), w = 0. Directional: xyz unit direction towards the light, w = 1.
  glm::vec4 light;
  // Directional: view-space depth (m, along the camera's forward axis) where cascade i ends;
  // cascade i covers [splits[i-1], splits[i]] (splits[-1] = camera near). Others: 0.
  glm::vec4 splits;
  // World size of one texel: directional, per cascade, metres; point/spot, x for every face, metres
  // per metre of distance along the face's axis (multiply by clip w); unused entries 0.
  glm::vec4 texel_m;
  // x = normal offset, y = offset towards the light (both in texels of the receiver's face),
  // z = near plane, w = far plane (m; perspective maps, else 0).
  glm::vec4 bias;
  // x = resolution r (texels per side), y = r / array size (a tile's uv size), z = 1 / array
  // size, w = the first layer holding tiles of resolution r.
  glm::vec4 extent;
  // x = light index in its FrameView column, y = type (BRUME_SHADOW_*), z = face/cascade count,
  // w = the tile of face 0 among resolution r's tiles (faces take consecutive tiles).
  glm::ivec4 info;
};
static_assert(sizeof(ShadowRecord) == 64 * BRUME_SHADOW_MAX_FACES + 6 * 16,
              "ShadowRecord must match std430 BrumeShadowRecord in shadow_common.glsl");

// Written by the shadow passes (shadow_passes.cpp); read by the lighting pass and any module
// that needs the lit region (light volumes). Absent when no light casts a shadow.
struct ShadowMaps {
  static constexpr std::string_view kBlackboardName = "shadow-maps";
  graph::TextureHandle depth;    // depth32f 2-D array, size x size x layers, window depth in [0, 1]
  graph::BufferHandle records;   // ShadowRecord[records_host.size()], std430
  std::uint32_t size = 0;        // texels per side of every layer
  std::uint32_t layers = 0;
  std::vector<ShadowRecord> records_host;  // the same records, for CPU-side readers (tests, tools)
};

// Where face `face` of a map lies in the array (ShadowRecord::info.w, extent.w); the GLSL's
// brume_shadow_tile computes the same.
struct ShadowTile {
  std::uint32_t layer = 0;
  glm::vec2 origin_uv{0.0f};    // lower-left corner of the tile in uv
  glm::uvec2 origin_texel{0};  // the same in texels (the viewport the face is drawn into)
};
[[nodiscard]] ShadowTile shadow_tile(const ShadowRecord& record, int face);

// The world point a texel of face `face` stores: texel (x, y) of the face's tile (0 .. r - 1,
// rows from the bottom) at window depth `depth`, through the inverse of the face's view_proj.
// What a pass that rebuilds the lit region (light volumes) reads from the maps.
[[nodiscard]] glm::vec3 shadow_texel_world(const ShadowRecord& record, int face, glm::uvec2 texel, float depth);

// Spot lights whose cos(outer half-angle) is below this (cones wider than ~60 degrees) get a
// six-face cube: one perspective map of such a cone spends most texels far off its axis, and at
// 90 degrees it cannot be built at all.
inline constexpr float kSpotCubeCosOuter = 0.5f;

}  // namespace brume::render

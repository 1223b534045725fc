// Shadow-map matrices: spot perspective from the cone, point-light cube faces, directional cascades fitted to the view and the scene.
//
// Conventions: GL clip space (z in [-w, w]), maps square, right-handed light views looking down
// their -Z. Matrices map world to the map's clip space; depth window z = ndc z / 2 + 1/2.
#pragma once

#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <span>

#include "brume/render/frame_view.hpp"
#include "brume/render/shadow_constants.h"

namespace brume::render {

// A world-space box; empty() until a point is added.
struct WorldBounds {
  glm::vec3 min{1.0e30f};
  glm::vec3 max{-1.0e30f};
  [[nodiscard]] bool empty() const { return min.x > max.x; }
  void add(glm::vec3 p);
  void add(const WorldBounds& b);
  // The box of `local` under `m` (the eight transformed corners).
  void add_transformed(const WorldBounds& local, const glm::mat4& m);
};

struct PerspectiveShadow {
  std::array<glm::mat4, BRUME_SHADOW_MAX_FACES> view_proj{};
  std::uint32_t faces = 1;
  float near_m = 0.0f, far_m = 0.0f;
  float texel_per_m = 0.0f;  // world size of one texel at 1 m along a face's axis
};

// The depth range of a perspective map: far = the light's range, or when unbounded (0) the
// farthest corner of the scene's bounds from the light (1 m when the scene is empty); near =
// far / kShadowNearRatio, at least kShadowMinNear_m (receivers nearer the light are not shadowed).
inline constexpr float kShadowNearRatio = 2000.0f;
inline constexpr float kShadowMinNear_m = 0.01f;
[[nodiscard]] float shadow_far_m(glm::vec3 light_position, float range_m, const WorldBounds& scene);
[[nodiscard]] float shadow_near_m(float far_m);

// Spot light (cos_outer >= kSpotCubeCosOuter): one square perspective map along `direction`
// whose half-angle covers the cone plus the PCF footprint (BRUME_SHADOW_PCF_RADIUS + 1 texels) at
// its rim. Wider cones: cube_shadow().
[[nodiscard]] PerspectiveShadow spot_shadow(glm::vec3 position, glm::vec3 direction, float cos_outer, float near_m,
                                            float far_m, std::uint32_t resolution);

// Point light: six 90-degree faces +X -X +Y -Y +Z -Z (GL's cube-map face orientations), which
// tile the sphere of directions; shadow_cube_face() picks the face that holds a direction.
[[nodiscard]] PerspectiveShadow cube_shadow(glm::vec3 position, float near_m, float far_m, std::uint32_t resolution);

// Practical split scheme (Zhang et al. 2006): split i of n between near and far is
// lambda * near (far/near)^(i/n) + (1 - lambda) (near + (far - near) i / n).
inline constexpr float kCascadeLambda = 0.75f;
[[nodiscard]] float practical_split(float near_m, float far_m, std::uint32_t i, std::uint32_t n, float lambda);

struct CascadeShadow {
  std::array<glm::mat4, BRUME_SHADOW_CASCADES> view_proj{};
  std::array<float, BRUME_SHADOW_CASCADES> split_far_m{};  // view depth where cascade i ends
  std::array<float, BRUME_SHADOW_CASCADES> texel_m{};      // world size of one texel
  std::uint32_t count = 0;
  float near_m = 0.0f;  // view depth where cascade 0 starts (the camera's near plane)
};

// Directional light travelling along `direction` (unit): `count` cascades over the camera's view
// depth [near, min(far, the scene's farthest point along the view axis)] split by
// practical_split(lambda). Each cascade is an orthographic square around the bounding sphere of
// its frustum slice, its radius rounded up to a step of 2^(1/16) and its centre snapped to
// whole texels of a light view anchored at the world origin, so moving or turning the camera
// moves the texel grid by whole texels only; its depth range spans the scene's bounds (every
// caster) and the slice.
[[nodiscard]] CascadeShadow directional_cascades(const CameraView& camera, glm::vec3 direction, const WorldBounds& scene,
                                                 std::uint32_t resolution, std::uint32_t count, float lambda);

// True when the box lies entirely outside one plane of the clip volume of `view_proj` (GL clip
// space: -w <= x, y, z <= w): no part of it can be drawn, so a shadow face skips it. Conservative:
// a box that misses the volume only across a corner may still count as inside.
[[nodiscard]] bool outside_clip_volume(const glm::mat4& view_proj, const WorldBounds& box);

// The eight world-space corners of the camera's frustum between view depths near_m and far_m.
[[nodiscard]] std::array<glm::vec3, 8> frustum_slice_corners(const CameraView& camera, float near_m, float far_m);

}  // namespace brume::render

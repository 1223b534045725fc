// Shadow-map matrices: cone and cube perspective maps, practical splits, cascades snapped to whole texels.
#include "brume/render/shadow_fit.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "brume/render/shadow_maps.hpp"

namespace brume::render {
namespace {

// An up vector not parallel to `forward`, fixed per direction so the map does not roll.
glm::vec3 up_for(glm::vec3 forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

}  // namespace

void WorldBounds::add(glm::vec3 p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void WorldBounds::add(const WorldBounds& b) {
  if (b.empty()) return;
  add(b.min);
  add(b.max);
}

void WorldBounds::add_transformed(const WorldBounds& local, const glm::mat4& m) {
  if (local.empty()) return;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c((i & 1) != 0 ? local.max.x : local.min.x, (i & 2) != 0 ? local.max.y : local.min.y,
                      (i & 4) != 0 ? local.max.z : local.min.z);
    add(glm::vec3(m * glm::vec4(c, 1.0f)));
  }
}

float shadow_far_m(glm::vec3 light_position, float range_m, const WorldBounds& scene) {
  if (range_m > 0.0f) return range_m;
  if (scene.empty()) return 1.0f;
  float far = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c((i & 1) != 0 ? scene.max.x : scene.min.x, (i & 2) != 0 ? scene.max.y : scene.min.y,
                      (i & 4) != 0 ? scene.max.z : scene.min.z);
    far = std::max(far, glm::length(c - light_position));
  }
  return std::max(far, 2.0f * kShadowMinNear_m);
}

float shadow_near_m(float far_m) { return std::max(far_m / kShadowNearRatio, kShadowMinNear_m); }

PerspectiveShadow spot_shadow(glm::vec3 position, glm::vec3 direction, float cos_outer, float near_m, float far_m,
                              std::uint32_t resolution) {
  PerspectiveShadow s;
  const float c = std::clamp(cos_outer, kSpotCubeCosOuter, 1.0f);
  const float tan_cone = std::sqrt(std::max(0.0f, 1.0f - c * c)) / c;
  // The PCF footprint of a point on the rim (R + 1 texels each side) stays inside the map, with
  // half a texel each side to spare for rounding.
  const float res = static_cast<float>(resolution);
  const float border = 2.0f * static_cast<float>(BRUME_SHADOW_PCF_RADIUS + 1) + 1.0f;
  const float tan_half = std::max(tan_cone, 1.0e-4f) * res / (res - border);
  const glm::mat4 proj = glm::perspective(2.0f * std::atan(tan_half), 1.0f, near_m, far_m);
  const glm::vec3 f = glm::normalize(direction);
  s.view_proj[0] = proj * glm::lookAt(position, position + f, up_for(f));
  for (std::size_t i = 1; i < s.view_proj.size(); ++i) s.view_proj[i] = glm::mat4(1.0f);
  s.faces = 1;
  s.near_m = near_m;
  s.far_m = far_m;
  s.texel_per_m = 2.0f * tan_half / res;
  return s;
}

PerspectiveShadow cube_shadow(glm::vec3 position, float near_m, float far_m, std::uint32_t resolution) {
  static const std::array<glm::vec3, 6> kForward{glm::vec3(1, 0, 0),  glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0),
                                                 glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),  glm::vec3(0, 0, -1)};
  static const std::array<glm::vec3, 6> kUp{glm::vec3(0, -1, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1),
                                            glm::vec3(0, 0, -1), glm::vec3(0, -1, 0), glm::vec3(0, -1, 0)};
  PerspectiveShadow s;
  const glm::mat4 proj = glm::perspective(0.5f * 3.14159265358979f, 1.0f, near_m, far_m);
  for (std::size_t i = 0; i < 6; ++i) s.view_proj[i] = proj * glm::lookAt(position, position + kForward[i], kUp[i]);
  s.faces = 6;
  s.near_m = near_m;
  s.far_m = far_m;
  s.texel_per_m = 2.0f / static_cast<float>(resolution);
  return s;
}

float practical_split(float near_m, float far_m, std::uint32_t i, std::uint32_t n, float lambda) {
  const float t = static_cast<float>(i) / static_cast<float>(n);
  const float log_split = near_m * std::pow(far_m / near_m, t);
  const float uniform_split = near_m + (far_m - near_m) * t;
  return lambda * log_split + (1.0f - lambda) * uniform_split;
}

bool outside_clip_volume(const glm::mat4& view_proj, const WorldBounds& box) {
  if (box.empty()) return true;
  std::array<glm::vec4, 8> c{};
  for (int i = 0; i < 8; ++i)
    c[static_cast<std::size_t>(i)] = view_proj * glm::vec4((i & 1) != 0 ? box.max.x : box.min.x,
                                                          (i & 2) != 0 ? box.max.y : box.min.y,
                                                          (i & 4) != 0 ? box.max.z : box.min.z, 1.0f);
  for (int axis = 0; axis < 3; ++axis)
    for (const float side : {-1.0f, 1.0f}) {
      bool all_out = true;
      for (const glm::vec4& p : c) all_out = all_out && side * p[axis] > p.w;
      if (all_out) return true;
    }
  return false;
}

std::array<glm::vec3, 8> frustum_slice_corners(const CameraView& camera, float near_m, float far_m) {
  const float aspect = camera.height > 0 ? static_cast<float>(camera.width) / static_cast<float>(camera.height) : 1.0f;
  const float ty = std::tan(0.5f * camera.vertical_fov_rad), tx = ty * aspect;
  const glm::mat4 inv_view = glm::inverse(camera.view);
  std::array<glm::vec3, 8> out{};
  for (int i = 0; i < 8; ++i) {
    const float d = (i & 4) != 0 ? far_m : near_m;
    const glm::vec4 v((i & 1) != 0 ? d * tx : -d * tx, (i & 2) != 0 ? d * ty : -d * ty, -d, 1.0f);
    out[static_cast<std::size_t>(i)] = glm::vec3(inv_view * v);
  }
  return out;
}

CascadeShadow directional_cascades(const CameraView& camera, glm::vec3 direction, const WorldBounds& scene,
                                   std::uint32_t resolution, std::uint32_t count, float lambda) {
  CascadeShadow s;
  s.count = std::clamp<std::uint32_t>(count, 1, BRUME_SHADOW_CASCADES);
  const float near = camera.near_m;
  float far = camera.far_m;
  const glm::mat4 inv_view = glm::inverse(camera.view);
  const glm::vec3 eye(inv_view[3]);
  const glm::vec3 forward = -glm::normalize(glm::vec3(inv_view[2]));
  if (!scene.empty()) {
    float deepest = 0.0f;
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 c((i & 1) != 0 ? scene.max.x : scene.min.x, (i & 2) != 0 ? scene.max.y : scene.min.y,
                        (i & 4) != 0 ? scene.max.z : scene.min.z);
      deepest = std::max(deepest, glm::dot(c - eye, forward));
    }
    far = std::clamp(deepest, 2.0f * near, far);
  }
  s.near_m = near;

  // Light space: a rotation only, so its texel grid is anchored at the world origin.
  const glm::vec3 to_light = -glm::normalize(direction);
  const glm::mat4 light_view = glm::lookAt(glm::vec3(0.0f), -to_light, up_for(-to_light));
  float scene_z_min = 1.0e30f, scene_z_max = -1.0e30f;
  if (!scene.empty()) {
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 c((i & 1) != 0 ? scene.max.x : scene.min.x, (i & 2) != 0 ? scene.max.y : scene.min.y,
                        (i & 4) != 0 ? scene.max.z : scene.min.z);
      const float z = (light_view * glm::vec4(c, 1.0f)).z;
      scene_z_min = std::min(scene_z_min, z);
      scene_z_max = std::max(scene_z_max, z);
    }
  }
  const float res = static_cast<float>(resolution);
  float begin = near;
  for (std::uint32_t i = 0; i < s.count; ++i) {
    const float end = practical_split(near, far, i + 1, s.count, lambda);
    const auto corners = frustum_slice_corners(camera, begin, end);
    glm::vec3 centre(0.0f);
    for (const glm::vec3& c : corners) centre += c;
    centre /= 8.0f;
    float radius = 0.0f;
    for (const glm::vec3& c : corners) radius = std::max(radius, glm::length(c - centre));
    // Rounded up to a step of 2^(1/16): the texel size changes only when the slice really grows.
    radius = std::exp2(std::ceil(std::log2(std::max(radius, 1.0e-3f)) * 16.0f) / 16.0f);
    const float texel = 2.0f * radius / res;
    glm::vec3 c_ls(light_view * glm::vec4(centre, 1.0f));
    c_ls.x = std::floor(c_ls.x / texel + 0.5f) * texel;
    c_ls.y = std::floor(c_ls.y / texel + 0.5f) * texel;
    // Looking down -Z: a point at light-space z lies at distance -z.
    float z_hi = c_ls.z + radius, z_lo = c_ls.z - radius;
    if (!scene.empty()) {
      z_hi = std::max(z_hi, scene_z_max);
      z_lo = std::min(z_lo, scene_z_min);
    }
    const float pad = 0.01f * (z_hi - z_lo) + texel;
    const glm::mat4 proj = glm::ortho(c_ls.x - radius, c_ls.x + radius, c_ls.y - radius, c_ls.y + radius,
                                      -(z_hi + pad), -(z_lo - pad));
    s.view_proj[i] = proj * light_view;
    s.split_far_m[i] = end;
    s.texel_m[i] = texel;
    begin = end;
  }
  for (std::uint32_t i = s.count; i < BRUME_SHADOW_CASCADES; ++i) s.view_proj[i] = glm::mat4(1.0f);
  return s;
}

}  // namespace brume::render

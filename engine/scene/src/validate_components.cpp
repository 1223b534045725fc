// Validation of every scene component: the message names component, field and offending value.
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "brume/scene/camera.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/light_shadow.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/scene/material.hpp"
#include "brume/scene/mesh_data.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/scene/point_light.hpp"
#include "brume/scene/scene_error.hpp"
#include "brume/scene/sky.hpp"
#include "brume/scene/spot_light.hpp"
#include "brume/scene/transform.hpp"
#include "brume/scene/translucent_material.hpp"
#include "vec_format.hpp"

namespace brume::scene {
namespace {

constexpr int kInvalid = code(SceneErrc::invalid_component);

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool non_negative(glm::vec3 v) { return v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f; }
bool in_unit(glm::vec3 v) { return non_negative(v) && v.x <= 1.0f && v.y <= 1.0f && v.z <= 1.0f; }

Status check_finite_non_negative(const char* component, const char* field, glm::vec3 v) {
  if (!finite(v) || !non_negative(v)) {
    return make_error(kInvalid, "{}.{} = {}: must be finite and >= 0", component, field, fmt_vec(v));
  }
  return {};
}
Status check_finite_non_negative(const char* component, const char* field, float v) {
  if (!std::isfinite(v) || v < 0.0f) {
    return make_error(kInvalid, "{}.{} = {}: must be finite and >= 0", component, field, v);
  }
  return {};
}
Status check_unit_interval(const char* component, const char* field, glm::vec3 v) {
  if (!finite(v) || !in_unit(v)) {
    return make_error(kInvalid, "{}.{} = {}: must lie in [0, 1]", component, field, fmt_vec(v));
  }
  return {};
}
Status check_unit_interval(const char* component, const char* field, float v) {
  if (!(v >= 0.0f && v <= 1.0f)) {
    return make_error(kInvalid, "{}.{} = {}: must lie in [0, 1]", component, field, v);
  }
  return {};
}
// g = +-1 makes Henyey-Greenstein a delta: every technique divides by (1 - g^2) somewhere.
Status check_asymmetry(const char* component, float g) {
  if (!(g > -1.0f && g < 1.0f)) {
    return make_error(kInvalid, "{}.g = {}: must lie strictly inside (-1, 1)", component, g);
  }
  return {};
}
Status check_bounds(const char* component, glm::vec3 lo, glm::vec3 hi) {
  if (!finite(lo) || !finite(hi) || !(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) {
    return make_error(kInvalid, "{}.bounds = [{}, {}]: min must be finite and below max on every axis",
                      component, fmt_vec(lo), fmt_vec(hi));
  }
  return {};
}

}  // namespace

glm::mat4 to_matrix(const Transform& t) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), t.translation_m);
  m = m * glm::mat4_cast(t.rotation);
  return glm::scale(m, t.scale);
}

Status validate(const Transform& t) {
  if (!finite(t.translation_m)) {
    return make_error(kInvalid, "Transform.translation_m = {}: must be finite", fmt_vec(t.translation_m));
  }
  if (!finite(t.scale) || t.scale.x == 0.0f || t.scale.y == 0.0f || t.scale.z == 0.0f) {
    return make_error(kInvalid, "Transform.scale = {}: must be finite and non-zero", fmt_vec(t.scale));
  }
  const float len = std::sqrt(glm::dot(t.rotation, t.rotation));
  // 1e-3 accepts quaternions written with 6 significant digits (hand-edited files) but not drift.
  if (!std::isfinite(len) || std::abs(len - 1.0f) > 1e-3f) {
    return make_error(kInvalid, "Transform.rotation = ({}, {}, {}, {}): must be a unit quaternion (length {})",
                      t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w, len);
  }
  return {};
}

Status validate(const Camera& c) {
  if (!(c.vertical_fov_rad > 0.0f && c.vertical_fov_rad < std::numbers::pi_v<float>)) {
    return make_error(kInvalid, "Camera.vertical_fov_rad = {}: must lie in (0, pi)", c.vertical_fov_rad);
  }
  if (!(c.near_m > 0.0f && c.near_m < c.far_m && std::isfinite(c.far_m))) {
    return make_error(kInvalid, "Camera.near_m = {}, far_m = {}: need 0 < near < far < inf", c.near_m, c.far_m);
  }
  if (!std::isfinite(c.aspect_ratio) || c.aspect_ratio < 0.0f) {
    return make_error(kInvalid, "Camera.aspect_ratio = {}: must be finite and >= 0", c.aspect_ratio);
  }
  return {};
}

Status validate(const LightShadow& s, const char* component) {
  const std::uint32_t r = s.resolution;
  if (r < kMinShadowResolution || r > kMaxShadowResolution || (r & (r - 1)) != 0) {
    return make_error(kInvalid, "{}.shadow.resolution = {}: must be a power of two in [{}, {}]", component, r,
                      kMinShadowResolution, kMaxShadowResolution);
  }
  return {};
}

Status validate(const PointLight& l) {
  BRUME_TRY(check_finite_non_negative("PointLight", "intensity_w_per_sr", l.intensity_w_per_sr));
  BRUME_TRY(check_finite_non_negative("PointLight", "range_m", l.range_m));
  return validate(l.shadow, "PointLight");
}

Status validate(const SpotLight& l) {
  BRUME_TRY(check_finite_non_negative("SpotLight", "intensity_w_per_sr", l.intensity_w_per_sr));
  BRUME_TRY(check_finite_non_negative("SpotLight", "range_m", l.range_m));
  const float half_pi = 0.5f * std::numbers::pi_v<float>;
  if (!(l.inner_cone_rad >= 0.0f && l.inner_cone_rad < l.outer_cone_rad && l.outer_cone_rad <= half_pi)) {
    return make_error(kInvalid, "SpotLight.inner_cone_rad = {}, outer_cone_rad = {}: need 0 <= inner < outer <= pi/2",
                      l.inner_cone_rad, l.outer_cone_rad);
  }
  return validate(l.shadow, "SpotLight");
}

Status validate(const DirectionalLight& l) {
  BRUME_TRY(check_finite_non_negative("DirectionalLight", "irradiance_w_per_m2", l.irradiance_w_per_m2));
  if (!(l.angular_radius_rad >= 0.0f && l.angular_radius_rad < 0.5f * std::numbers::pi_v<float>)) {
    return make_error(kInvalid, "DirectionalLight.angular_radius_rad = {}: must lie in [0, pi/2)", l.angular_radius_rad);
  }
  return validate(l.shadow, "DirectionalLight");
}

Status validate(const ParticipatingMedium& m) {
  BRUME_TRY(check_finite_non_negative("ParticipatingMedium", "extinction_per_m", m.extinction_per_m));
  BRUME_TRY(check_unit_interval("ParticipatingMedium", "albedo", m.albedo));
  BRUME_TRY(check_asymmetry("ParticipatingMedium", m.g));
  if (m.phase_mode != PhaseMode::legendre && m.phase_mode != PhaseMode::exact) {
    return make_error(kInvalid, "ParticipatingMedium.phase_mode = {}: unknown", static_cast<int>(m.phase_mode));
  }
  if (m.legendre_order < 0 || m.legendre_order > kMaxLegendreOrder) {
    return make_error(kInvalid, "ParticipatingMedium.legendre_order = {}: must lie in [0, {}]", m.legendre_order,
                      kMaxLegendreOrder);
  }
  if (m.bounded) BRUME_TRY(check_bounds("ParticipatingMedium", m.bounds_min_m, m.bounds_max_m));
  return {};
}

glm::vec3 sigma_a_from_volume(glm::vec3 attenuation_color, float attenuation_distance_m) {
  if (std::isinf(attenuation_distance_m)) return glm::vec3(0.0f);
  glm::vec3 s;
  for (int i = 0; i < 3; ++i) {
    // A channel of colour 0 absorbs everything: clamp to the smallest positive float rather than inf.
    const float c = std::max(attenuation_color[i], std::numeric_limits<float>::min());
    s[i] = -std::log(c) / attenuation_distance_m;
  }
  return s;
}

Status validate(const TranslucentMaterial& m) {
  BRUME_TRY(check_unit_interval("TranslucentMaterial", "transmission", m.transmission));
  if (!(m.ior >= 1.0f) || !std::isfinite(m.ior)) {
    return make_error(kInvalid, "TranslucentMaterial.ior = {}: must be finite and >= 1", m.ior);
  }
  BRUME_TRY(check_finite_non_negative("TranslucentMaterial", "thickness_m", m.thickness_m));
  if (!(m.attenuation_distance_m > 0.0f)) {
    return make_error(kInvalid, "TranslucentMaterial.attenuation_distance_m = {}: must be > 0 (inf = none)",
                      m.attenuation_distance_m);
  }
  BRUME_TRY(check_unit_interval("TranslucentMaterial", "attenuation_color", m.attenuation_color));
  BRUME_TRY(check_finite_non_negative("TranslucentMaterial", "sigma_a_per_m", m.sigma_a_per_m));
  BRUME_TRY(check_finite_non_negative("TranslucentMaterial", "sigma_s_reduced_per_m", m.sigma_s_reduced_per_m));
  BRUME_TRY(check_asymmetry("TranslucentMaterial", m.g));
  if (m.density_grid < -1) {
    return make_error(kInvalid, "TranslucentMaterial.density_grid = {}: must be -1 or a grid index", m.density_grid);
  }
  return {};
}

Status validate(const LpvVolume& v) {
  BRUME_TRY(check_bounds("LpvVolume", v.bounds_min_m, v.bounds_max_m));
  for (int i = 0; i < 3; ++i) {
    if (v.resolution[i] < 1 || v.resolution[i] > 512) {
      return make_error(kInvalid, "LpvVolume.resolution[{}] = {}: must lie in [1, 512]", i, v.resolution[i]);
    }
  }
  if (v.propagation_iterations < 1 || v.propagation_iterations > 256) {
    return make_error(kInvalid, "LpvVolume.propagation_iterations = {}: must lie in [1, 256]",
                      v.propagation_iterations);
  }
  if (v.bounds_mode != LpvBoundsMode::fixed && v.bounds_mode != LpvBoundsMode::follow) {
    return make_error(kInvalid, "LpvVolume.bounds_mode = {}: must be fixed (0) or follow (1)",
                      static_cast<int>(v.bounds_mode));
  }
  for (int i = 0; v.bounds_mode == LpvBoundsMode::follow && i < 3; ++i) {
    if (2 * v.follow_margin_cells >= v.resolution[i]) {
      return make_error(kInvalid, "LpvVolume.follow_margin_cells = {}: must leave cells for the object (resolution[{}] = {})",
                        v.follow_margin_cells, i, v.resolution[i]);
    }
  }
  return {};
}

Status validate(const CloudVolume& v) {
  BRUME_TRY(check_bounds("CloudVolume", v.bounds_min_m, v.bounds_max_m));
  BRUME_TRY(check_finite_non_negative("CloudVolume", "extinction_per_m", v.extinction_per_m));
  BRUME_TRY(check_unit_interval("CloudVolume", "albedo", v.albedo));
  BRUME_TRY(check_asymmetry("CloudVolume", v.g));
  if (v.density_grid < 0) {
    return make_error(kInvalid, "CloudVolume.density_grid = {}: a cloud needs a density grid", v.density_grid);
  }
  return {};
}

Status validate(const DensityGrid& g) {
  std::size_t n = 1;
  for (int i = 0; i < 3; ++i) {
    if (g.size[i] == 0) return make_error(kInvalid, "DensityGrid.size[{}] = 0: grids must be non-empty", i);
    n *= g.size[i];
  }
  if (g.values.size() != n) {
    return make_error(kInvalid, "DensityGrid.values: {} entries for a {}x{}x{} grid ({} expected)", g.values.size(),
                      g.size[0], g.size[1], g.size[2], n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(g.values[i]) || g.values[i] < 0.0f) {
      return make_error(kInvalid, "DensityGrid.values[{}] = {}: must be finite and >= 0", i, g.values[i]);
    }
  }
  return {};
}

Status validate(const Sky& s) {
  BRUME_TRY(check_finite_non_negative("Sky", "zenith_radiance_w_per_m2_sr", s.zenith_radiance_w_per_m2_sr));
  return check_finite_non_negative("Sky", "horizon_radiance_w_per_m2_sr", s.horizon_radiance_w_per_m2_sr);
}

Status validate(const Material& m) {
  const glm::vec4 c = m.base_color_factor;
  if (!finite(glm::vec3(c)) || !std::isfinite(c.w) || !in_unit(glm::vec3(c)) || c.w < 0.0f || c.w > 1.0f) {
    return make_error(kInvalid, "Material.base_color_factor = ({}, {}, {}, {}): must lie in [0, 1]", c.x, c.y, c.z,
                      c.w);
  }
  BRUME_TRY(check_unit_interval("Material", "metallic_factor", m.metallic_factor));
  BRUME_TRY(check_unit_interval("Material", "roughness_factor", m.roughness_factor));
  BRUME_TRY(check_finite_non_negative("Material", "emissive_factor", m.emissive_factor));
  BRUME_TRY(check_unit_interval("Material", "alpha_cutoff", m.alpha_cutoff));
  if (m.translucent) BRUME_TRY(validate(*m.translucent));
  return {};
}

Status validate(const Primitive& p) {
  const std::size_t n = p.positions.size();
  if (p.normals.size() != n) {
    return make_error(kInvalid, "Primitive.normals: {} entries for {} positions", p.normals.size(), n);
  }
  if (!p.tangents.empty() && p.tangents.size() != n) {
    return make_error(kInvalid, "Primitive.tangents: {} entries for {} positions", p.tangents.size(), n);
  }
  if (!p.uvs.empty() && p.uvs.size() != n) {
    return make_error(kInvalid, "Primitive.uvs: {} entries for {} positions", p.uvs.size(), n);
  }
  if (p.indices.size() % 3 != 0) {
    return make_error(kInvalid, "Primitive.indices: {} entries is not a whole number of triangles", p.indices.size());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(p.positions[i])) {
      return make_error(kInvalid, "Primitive.positions[{}] = {}: must be finite", i, fmt_vec(p.positions[i]));
    }
    if (!finite(p.normals[i])) {
      return make_error(kInvalid, "Primitive.normals[{}] = {}: must be finite", i, fmt_vec(p.normals[i]));
    }
  }
  for (std::size_t i = 0; i < p.indices.size(); ++i) {
    if (p.indices[i] >= n) {
      return make_error(kInvalid, "Primitive.indices[{}] = {}: out of range ({} vertices)", i, p.indices[i], n);
    }
  }
  return {};
}

}  // namespace brume::scene

// The FrameView boundary check: each row rebuilt as its component and validated by scene::validate.
#include "brume/render/frame_view_validation.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <cmath>
#include <initializer_list>

#include "brume/render/render_error.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/point_light.hpp"
#include "brume/scene/sky.hpp"
#include "brume/scene/spot_light.hpp"

namespace brume::render {
namespace {

constexpr RenderErrc kBad = RenderErrc::invalid_scene;

Status in_row(Status s, const char* column, std::size_t row) {
  if (!s) return s.error().with_context(fmt::format("FrameView.{}[{}]", column, row));
  return s;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// The columns of one light type must have one row per light; a host that pushes a value into one
// column and forgets another would otherwise shift every later light's fields.
Status same_rows(const char* type, std::initializer_list<std::size_t> sizes) {
  const std::size_t first = *sizes.begin();
  for (std::size_t n : sizes)
    if (n != first)
      return make_error(kBad, "FrameView.{}: columns have {} and {} rows: every column needs one row per light", type,
                        first, n);
  return {};
}

// Directions are used as unit vectors without renormalising (the passes' dot products assume it).
Status unit_direction(const glm::vec3& d, const char* column, std::size_t row) {
  const float len = glm::length(d);
  if (!finite(d) || !(std::abs(len - 1.0f) <= 1e-3f))
    return make_error(kBad, "FrameView.{}[{}] = ({}, {}, {}): must be a unit vector (length {})", column, row, d.x, d.y,
                      d.z, len);
  return {};
}

Status validate_camera(const CameraView& c) {
  if (c.width == 0 || c.height == 0)
    return make_error(kBad, "FrameView.camera: viewport {}x{} is empty", c.width, c.height);
  const scene::Camera as_component{c.vertical_fov_rad, c.near_m, c.far_m, 0.0f};
  if (Status s = scene::validate(as_component); !s) return s.error().with_context("FrameView.camera");
  const std::pair<const char*, const glm::mat4*> matrices[] = {
      {"view", &c.view}, {"proj", &c.proj}, {"view_proj", &c.view_proj}, {"inv_view_proj", &c.inv_view_proj}};
  for (const auto& [name, m] : matrices)
    if (!finite(*m)) return make_error(kBad, "FrameView.camera.{}: has a non-finite entry", name);
  if (!finite(c.position_m)) return make_error(kBad, "FrameView.camera.position_m: has a non-finite entry");
  return {};
}

Status validate_point_lights(const PointLightColumns& p) {
  BRUME_TRY(same_rows("point_lights", {p.position_m.size(), p.intensity_w_per_sr.size(), p.range_m.size(), p.shadow.size()}));
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!finite(p.position_m[i]))
      return make_error(kBad, "FrameView.point_lights.position_m[{}]: has a non-finite entry", i);
    BRUME_TRY(in_row(scene::validate(scene::PointLight{p.intensity_w_per_sr[i], p.range_m[i], p.shadow[i]}),
                     "point_lights", i));
  }
  return {};
}

Status validate_spot_lights(const SpotLightColumns& s) {
  BRUME_TRY(same_rows("spot_lights", {s.position_m.size(), s.direction.size(), s.intensity_w_per_sr.size(),
                                      s.range_m.size(), s.cos_inner.size(), s.cos_outer.size(), s.shadow.size()}));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!finite(s.position_m[i]))
      return make_error(kBad, "FrameView.spot_lights.position_m[{}]: has a non-finite entry", i);
    BRUME_TRY(unit_direction(s.direction[i], "spot_lights.direction", i));
    // The component's 0 <= inner < outer <= pi/2, in the cosines the column holds. In float the
    // cosines of a valid cone may round to equal (inner 0.999 mrad, outer 1 mrad), and cos(pi/2)
    // rounds to -4.4e-8: both are valid rows, and the falloff's divisor has a floor for the first.
    const float ci = s.cos_inner[i], co = s.cos_outer[i];
    if (!(co >= -1e-6f && co <= ci && ci <= 1.0f))
      return make_error(kBad,
                        "FrameView.spot_lights[{}]: cos_inner = {}, cos_outer = {}: need 0 <= cos_outer <= cos_inner <= 1 "
                        "(SpotLight's 0 <= inner < outer <= pi/2)",
                        i, ci, co);
    scene::SpotLight as_component;
    as_component.intensity_w_per_sr = s.intensity_w_per_sr[i];
    as_component.range_m = s.range_m[i];
    as_component.shadow = s.shadow[i];
    // The cone was checked above in cosines; acos of them could round inner onto outer.
    BRUME_TRY(in_row(scene::validate(as_component), "spot_lights", i));
  }
  return {};
}

Status validate_directional_lights(const DirectionalLightColumns& d) {
  BRUME_TRY(same_rows("directional_lights", {d.direction.size(), d.irradiance_w_per_m2.size(),
                                             d.angular_radius_rad.size(), d.shadow.size()}));
  for (std::size_t i = 0; i < d.size(); ++i) {
    BRUME_TRY(unit_direction(d.direction[i], "directional_lights.direction", i));
    BRUME_TRY(in_row(scene::validate(scene::DirectionalLight{d.irradiance_w_per_m2[i], d.angular_radius_rad[i], d.shadow[i]}),
                     "directional_lights", i));
  }
  return {};
}

}  // namespace

Status validate_frame_view(const FrameView& view, std::size_t mesh_count) {
  BRUME_TRY(validate_camera(view.camera));
  BRUME_TRY(validate_point_lights(view.point_lights));
  BRUME_TRY(validate_spot_lights(view.spot_lights));
  BRUME_TRY(validate_directional_lights(view.directional_lights));
  if (view.sky.present) {
    const scene::Sky as_component{view.sky.zenith_radiance_w_per_m2_sr, view.sky.horizon_radiance_w_per_m2_sr};
    if (Status s = scene::validate(as_component); !s) return s.error().with_context("FrameView.sky");
  }
  if (view.medium.present)
    if (Status s = scene::validate(view.medium.medium); !s) return s.error().with_context("FrameView.medium");
  const DrawColumns& d = view.draws;
  if (d.mesh.size() != d.world.size())
    return make_error(kBad, "FrameView.draws: mesh has {} rows, world {}: every column needs one row per draw",
                      d.mesh.size(), d.world.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d.mesh[i] >= mesh_count)
      return make_error(kBad, "FrameView.draws.mesh[{}] = {}: the GpuScene has {} meshes", i, d.mesh[i], mesh_count);
    if (!finite(d.world[i])) return make_error(kBad, "FrameView.draws.world[{}]: has a non-finite entry", i);
  }
  return {};
}

}  // namespace brume::render

// Extraction from the registry into a FrameView, and the local-to-world transform system.
#include "brume/render/extract.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "brume/render/world_transform.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/instantiate.hpp"
#include "brume/scene/mesh_renderer.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/point_light.hpp"
#include "brume/scene/sky.hpp"
#include "brume/scene/spot_light.hpp"
#include "brume/scene/transform.hpp"
#include "brume/render/render_error.hpp"

namespace brume::render {

Status update_world_transforms(ecs::Registry& registry) {
  // Roots first; then children ordered by depth so every parent's matrix is final before its
  // children read it. A chain longer than the number of entities is a cycle.
  const auto parent_of = [&](ecs::Entity e) -> ecs::Entity {
    const scene::SceneNode* n = registry.try_get<scene::SceneNode>(e);
    return n != nullptr ? n->parent : ecs::Entity{};
  };
  std::vector<ecs::Entity> pending;
  std::vector<ecs::Entity> missing;
  registry.view<const scene::Transform>().each([&](ecs::Entity e, const scene::Transform&) {
    if (!registry.has<WorldTransform>(e)) missing.push_back(e);
  });
  // Emplacing during the view's walk is not allowed (engine/ecs/README.md): add them after it.
  for (ecs::Entity e : missing) registry.emplace<WorldTransform>(e);
  registry.view<const scene::Transform>().each([&](ecs::Entity e, const scene::Transform& t) {
    if (!parent_of(e).valid()) {
      registry.get<WorldTransform>(e).matrix = scene::to_matrix(t);
    } else {
      pending.push_back(e);
    }
  });
  if (pending.empty()) return {};
  // Order children after parents: depth of each pending entity, then a stable sort by depth.
  std::vector<std::pair<std::uint32_t, ecs::Entity>> by_depth;
  by_depth.reserve(pending.size());
  const std::uint32_t limit = registry.alive() + 1;
  for (ecs::Entity e : pending) {
    std::uint32_t depth = 0;
    ecs::Entity cur = e;
    for (ecs::Entity p = parent_of(cur); p.valid(); p = parent_of(cur)) {
      if (!registry.valid(p)) return make_error(RenderErrc::invalid_scene, "entity {}: SceneNode.parent names a destroyed entity", e.index);
      if (!registry.has<scene::Transform>(p))
        return make_error(RenderErrc::invalid_scene, "entity {}: SceneNode.parent {} has no Transform", e.index, p.index);
      cur = p;
      if (++depth > limit) return make_error(RenderErrc::invalid_scene, "entity {}: Parent chain forms a cycle", e.index);
    }
    by_depth.emplace_back(depth, e);
  }
  std::stable_sort(by_depth.begin(), by_depth.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [depth, e] : by_depth) {
    const glm::mat4 parent = registry.get<WorldTransform>(parent_of(e)).matrix;
    registry.get<WorldTransform>(e).matrix = parent * scene::to_matrix(registry.get<scene::Transform>(e));
  }
  return {};
}

namespace {

template <class Component>
Status validated(const Component& c, ecs::Entity e, const char* what) {
  Status s = scene::validate(c);
  if (!s) return s.error().with_context(fmt::format("entity {}: {}", e.index, what));
  return s;
}

// The node's -Z axis in world space: where spot and directional lights shine (glTF's convention).
// A direction transforms by the matrix's upper 3x3; a scale of zero leaves no direction.
Status travel_direction(const glm::mat4& world, ecs::Entity e, const char* what, glm::vec3& out) {
  const glm::vec3 d = -glm::vec3(world[2]);
  const float len = glm::length(d);
  if (!(len > 1e-20f) || !std::isfinite(len))
    return make_error(RenderErrc::invalid_scene,
                      "entity {}: {}: WorldTransform's -Z axis has length {}, no direction to shine along", e.index,
                      what, len);
  out = d / len;
  return {};
}

}  // namespace

Status extract_frame(const ecs::Registry& registry, const ExtractDesc& desc, FrameView& out) {
  out.clear();
  out.frame = desc.frame;
  out.time_s = desc.time_s;
  if (desc.width == 0 || desc.height == 0)
    return make_error(RenderErrc::invalid_desc, "extract_frame: viewport {}x{} is empty", desc.width, desc.height);

  const auto* cam = registry.try_get<scene::Camera>(desc.camera);
  const auto* cam_world = registry.try_get<WorldTransform>(desc.camera);
  if (cam == nullptr || cam_world == nullptr)
    return make_error(RenderErrc::invalid_scene, "extract_frame: camera entity {} needs Camera and WorldTransform components",
                      desc.camera.index);
  if (Status s = scene::validate(*cam); !s) return s.error().with_context(fmt::format("entity {}: Camera", desc.camera.index));
  CameraView& c = out.camera;
  c.width = desc.width;
  c.height = desc.height;
  c.near_m = cam->near_m;
  c.far_m = cam->far_m;
  c.vertical_fov_rad = cam->vertical_fov_rad;
  const float aspect = cam->aspect_ratio > 0.0f ? cam->aspect_ratio
                                                : static_cast<float>(desc.width) / static_cast<float>(desc.height);
  c.view = glm::inverse(cam_world->matrix);
  c.proj = glm::perspective(cam->vertical_fov_rad, aspect, cam->near_m, cam->far_m);
  c.view_proj = c.proj * c.view;
  c.inv_view_proj = glm::inverse(c.view_proj);
  c.position_m = glm::vec3(cam_world->matrix[3]);

  Status status;
  registry.view<const scene::PointLight, const WorldTransform>().each(
      [&](ecs::Entity e, const scene::PointLight& l, const WorldTransform& w) {
        if (!status) return;
        status = validated(l, e, "PointLight");
        if (!status) return;
        out.point_lights.position_m.emplace_back(w.matrix[3]);
        out.point_lights.intensity_w_per_sr.push_back(l.intensity_w_per_sr);
        out.point_lights.range_m.push_back(l.range_m);
        out.point_lights.shadow.push_back(l.shadow);
      });
  registry.view<const scene::SpotLight, const WorldTransform>().each(
      [&](ecs::Entity e, const scene::SpotLight& l, const WorldTransform& w) {
        if (!status) return;
        status = validated(l, e, "SpotLight");
        if (!status) return;
        glm::vec3 dir{0.0f};
        status = travel_direction(w.matrix, e, "SpotLight", dir);
        if (!status) return;
        SpotLightColumns& sc = out.spot_lights;
        sc.position_m.emplace_back(w.matrix[3]);
        sc.direction.push_back(dir);
        sc.intensity_w_per_sr.push_back(l.intensity_w_per_sr);
        sc.range_m.push_back(l.range_m);
        sc.cos_inner.push_back(std::cos(l.inner_cone_rad));
        sc.cos_outer.push_back(std::cos(l.outer_cone_rad));
        sc.shadow.push_back(l.shadow);
      });
  registry.view<const scene::DirectionalLight, const WorldTransform>().each(
      [&](ecs::Entity e, const scene::DirectionalLight& l, const WorldTransform& w) {
        if (!status) return;
        status = validated(l, e, "DirectionalLight");
        if (!status) return;
        glm::vec3 dir{0.0f};
        status = travel_direction(w.matrix, e, "DirectionalLight", dir);
        if (!status) return;
        DirectionalLightColumns& dc = out.directional_lights;
        dc.direction.push_back(dir);
        dc.irradiance_w_per_m2.push_back(l.irradiance_w_per_m2);
        dc.angular_radius_rad.push_back(l.angular_radius_rad);
        dc.shadow.push_back(l.shadow);
      });
  registry.view<const scene::Sky>().each([&](ecs::Entity e, const scene::Sky& sky) {
    if (!status) return;
    status = validated(sky, e, "Sky");
    if (!status) return;
    // One sky per view; the first one wins, as for the medium.
    if (!out.sky.present) out.sky = SkyView{true, sky.zenith_radiance_w_per_m2_sr, sky.horizon_radiance_w_per_m2_sr};
  });
  registry.view<const scene::MeshRenderer, const WorldTransform>().each(
      [&](ecs::Entity, const scene::MeshRenderer& m, const WorldTransform& w) {
        out.draws.mesh.push_back(m.mesh);
        out.draws.world.push_back(w.matrix);
      });
  registry.view<const scene::ParticipatingMedium>().each([&](ecs::Entity e, const scene::ParticipatingMedium& m) {
    if (!status) return;
    status = validated(m, e, "ParticipatingMedium");
    if (!status) return;
    // One global medium per view (the airlight model is homogeneous); the first one wins.
    if (!out.medium.present) out.medium = MediumView{true, m};
  });
  if (!status) {
    out.clear();
    return status;
  }
  return {};
}

}  // namespace brume::render

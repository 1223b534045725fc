// Extraction from the registry into a FrameView, and the local-to-world transform system.
#include "brume/render/extract.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <algorithm>
#include <vector>

#include "brume/render/world_transform.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/instantiate.hpp"
#include "brume/scene/mesh_renderer.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/scene/point_light.hpp"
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
        if (Status s = scene::validate(l); !s) {
          status = s.error().with_context(fmt::format("entity {}: PointLight", e.index));
          return;
        }
        out.point_lights.position_m.emplace_back(w.matrix[3]);
        out.point_lights.intensity_w_per_sr.push_back(l.intensity_w_per_sr);
      });
  registry.view<const scene::MeshRenderer, const WorldTransform>().each(
      [&](ecs::Entity, const scene::MeshRenderer& m, const WorldTransform& w) {
        out.draws.mesh.push_back(m.mesh);
        out.draws.world.push_back(w.matrix);
      });
  registry.view<const scene::ParticipatingMedium>().each([&](ecs::Entity e, const scene::ParticipatingMedium& m) {
    if (!status) return;
    if (Status s = scene::validate(m); !s) {
      status = s.error().with_context(fmt::format("entity {}: ParticipatingMedium", e.index));
      return;
    }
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

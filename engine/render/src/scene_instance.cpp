// Scene instantiation: validate everything, then create entities (so an error leaves no partial scene).
#include "brume/render/scene_instance.hpp"

#include "brume/render/world_transform.hpp"
#include "brume/scene/mesh_renderer.hpp"

namespace brume::render {

Result<SceneInstance> spawn_scene(const scene::SceneData& scene, ecs::Registry& registry) {
  BRUME_TRY(scene::validate(scene));
  SceneInstance inst;
  inst.nodes.reserve(scene.nodes.size());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const scene::Node& n = scene.nodes[i];
    const ecs::Entity e = registry.create();
    registry.emplace<scene::Transform>(e, n.local);
    registry.emplace<WorldTransform>(e);
    if (n.parent != scene::kNone) registry.emplace<Parent>(e, Parent{inst.nodes[static_cast<std::size_t>(n.parent)]});
    if (n.mesh != scene::kNone) registry.emplace<scene::MeshRenderer>(e, scene::MeshRenderer{static_cast<std::uint32_t>(n.mesh), true});
    if (n.light != scene::kNone) {
      std::visit([&](const auto& light) { registry.emplace<std::decay_t<decltype(light)>>(e, light); },
                 scene.lights[static_cast<std::size_t>(n.light)].value);
    }
    if (n.camera != scene::kNone) {
      registry.emplace<scene::Camera>(e, scene.cameras[static_cast<std::size_t>(n.camera)]);
      if (!inst.camera.valid()) inst.camera = e;
    }
    inst.nodes.push_back(e);
  }
  if (!inst.camera.valid()) {
    inst.camera = registry.create();
    registry.emplace<scene::Transform>(inst.camera);
    registry.emplace<WorldTransform>(inst.camera);
    registry.emplace<scene::Camera>(inst.camera);
  }
  for (const auto& m : scene.media) {
    const ecs::Entity e = registry.create();
    registry.emplace<scene::ParticipatingMedium>(e, m);
    inst.media.push_back(e);
  }
  return inst;
}

}  // namespace brume::render

// spawn_scene: the scene's own instantiation, then a camera (added when the scene has none).
#include "brume/render/scene_instance.hpp"

#include "brume/render/world_transform.hpp"
#include "brume/scene/camera.hpp"

namespace brume::render {

Result<SceneInstance> spawn_scene(const scene::SceneData& scene, ecs::Registry& registry) {
  auto inst = scene::instantiate(scene, registry);
  BRUME_TRY(inst);
  SceneInstance out;
  out.nodes = std::move(inst->nodes);
  out.media = std::move(inst->media);
  for (ecs::Entity e : out.nodes) {
    if (registry.has<scene::Camera>(e)) {
      out.camera = e;
      break;
    }
  }
  if (!out.camera.valid()) {
    out.camera = registry.create();
    registry.emplace<scene::Transform>(out.camera);
    registry.emplace<scene::Camera>(out.camera);
  }
  return out;
}

}  // namespace brume::render

// spawn_scene: turns a SceneData into registry entities (Transform, Parent, MeshRenderer, lights, cameras, media).
#pragma once

#include <vector>

#include "brume/base/error.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::render {

struct SceneInstance {
  std::vector<ecs::Entity> nodes;  // by SceneData node index
  ecs::Entity camera;              // the first node with a camera, or a new camera entity
  std::vector<ecs::Entity> media;  // one entity per SceneData::media entry
};

// Validates the whole SceneData first: on an error nothing is added to the registry.
[[nodiscard]] Result<SceneInstance> spawn_scene(const scene::SceneData& scene, ecs::Registry& registry);

}  // namespace brume::render

// spawn_scene: scene::instantiate plus what rendering needs: a camera entity and WorldTransforms.
#pragma once

#include <vector>

#include "brume/base/error.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/scene/instantiate.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::render {

struct SceneInstance {
  std::vector<ecs::Entity> nodes;  // by SceneData node index
  ecs::Entity camera;              // the first node with a camera, or a new camera entity
  std::vector<ecs::Entity> media;  // as scene::InstantiatedScene::media
};

// All or nothing, as scene::instantiate: on an error the registry is untouched.
[[nodiscard]] Result<SceneInstance> spawn_scene(const scene::SceneData& scene, ecs::Registry& registry);

}  // namespace brume::render

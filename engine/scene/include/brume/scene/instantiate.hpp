// instantiate(): turns a SceneData into ECS entities (one per node, one per scene-level medium).
//
// All or nothing: the scene is validated first, so on error the registry is untouched. Meshes,
// materials and grids stay in the SceneData (MeshRenderer and friends index into it), so the
// SceneData must outlive the entities that refer to it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/ecs/entity.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

// Hierarchy and provenance of a node entity.
struct SceneNode {
  ecs::Entity parent;           // invalid for roots
  std::int32_t source_node = -1;  // index into SceneData::nodes
  std::string name;
};

struct InstantiatedScene {
  std::vector<ecs::Entity> nodes;  // same order as SceneData::nodes
  std::vector<ecs::Entity> media;  // participating media, then LPV volumes, then cloud volumes
  ecs::Entity sky;                 // the Sky's own entity; invalid when the scene has none
};

// Components: Transform + SceneNode on every node; MeshRenderer, Camera, PointLight, SpotLight
// or DirectionalLight where the node has them; ParticipatingMedium, LpvVolume, CloudVolume and
// the Sky on their own entities.
[[nodiscard]] Result<InstantiatedScene> instantiate(const SceneData& scene, ecs::Registry& registry);

}  // namespace brume::scene

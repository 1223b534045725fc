// SceneAnimation: what moves in a procedural scene, as data and functions of time. A host applies
// it before each frame: node transforms to the registry, rebuilt meshes to the GPU scene. The same
// time always gives the same transforms and the same meshes (no state carried between frames).
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/scene/mesh_data.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

// The node's local translation is rest_m + offset_m(t).
struct NodeTranslationTrack {
  std::int32_t node = kNone;
  glm::vec3 rest_m{0.0f};
  glm::vec3 (*offset_m)(double time_s) = nullptr;
};

// The node's local rotation is rotation(t).
struct NodeRotationTrack {
  std::int32_t node = kNone;
  glm::quat (*rotation)(double time_s) = nullptr;
};

// The mesh is polygonise_slime(SlimeField(seed, balls), t, resolution), drawn with `material`.
struct SlimeMeshTrack {
  std::int32_t mesh = kNone;
  std::int32_t material = -1;
  std::uint64_t seed = 1;
  int balls = 9;
  std::uint32_t resolution = 64;
};

struct SceneAnimation {
  std::vector<NodeTranslationTrack> translations;
  std::vector<NodeRotationTrack> rotations;
  std::vector<SlimeMeshTrack> slimes;

  [[nodiscard]] bool empty() const { return translations.empty() && rotations.empty() && slimes.empty(); }
};

// The animation of the procedural scene `name` as its builder made `scene` with `seed`: slime (the
// slime mesh re-polygonised: its blobs merge and split), fan (the blades' node turning by
// fan_blades_rotation), village (the slime's node creeping by village_slime_offset_m); empty for
// the static scenes. An error names the node or mesh the animation needs and the scene lacks.
[[nodiscard]] Result<SceneAnimation> procedural_scene_animation(std::string_view name, const SceneData& scene,
                                                                std::uint64_t seed);

[[nodiscard]] glm::vec3 translation_at(const NodeTranslationTrack& track, double time_s);
[[nodiscard]] MeshData slime_mesh_at(const SlimeMeshTrack& track, double time_s);

}  // namespace brume::scene

// The procedural scenes' animations: which node or mesh moves, found by the names the builders give.
#include "brume/scene/scene_animation.hpp"

#include "brume/scene/fan.hpp"
#include "brume/scene/scene_error.hpp"
#include "brume/scene/slime.hpp"
#include "brume/scene/village.hpp"

namespace brume::scene {
namespace {

Result<std::int32_t> node_named(std::string_view scene_name, const SceneData& s, std::string_view node) {
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].name == node) return static_cast<std::int32_t>(i);
  return make_error(SceneErrc::invalid_scene, "scene '{}': no node '{}' for its animation", scene_name, node);
}

Result<SlimeMeshTrack> slime_track(std::string_view scene_name, const SceneData& s, std::int32_t node,
                                   std::uint64_t seed, int balls, std::uint32_t resolution) {
  const std::int32_t mesh = s.nodes[static_cast<std::size_t>(node)].mesh;
  if (mesh < 0 || static_cast<std::size_t>(mesh) >= s.meshes.size() ||
      s.meshes[static_cast<std::size_t>(mesh)].primitives.size() != 1)
    return make_error(SceneErrc::invalid_scene, "scene '{}': node 'slime' has no one-primitive mesh to re-polygonise",
                      scene_name);
  return SlimeMeshTrack{mesh, s.meshes[static_cast<std::size_t>(mesh)].primitives[0].material, seed, balls, resolution};
}

}  // namespace

Result<SceneAnimation> procedural_scene_animation(std::string_view name, const SceneData& scene, std::uint64_t seed) {
  SceneAnimation a;
  if (name == "slime") {
    auto node = node_named(name, scene, "slime");
    BRUME_TRY(node);
    // build_slime's field: SlimeField(seed) on the default grid.
    auto track = slime_track(name, scene, *node, seed, 9, kSlimeDefaultResolution);
    BRUME_TRY(track);
    a.slimes.push_back(*track);
  } else if (name == "fan") {
    auto node = node_named(name, scene, "fan-blades");
    BRUME_TRY(node);
    a.rotations.push_back({*node, fan_blades_rotation});
  } else if (name == "village") {
    // The village's slime keeps its t = 0 shape: re-polygonised it could leave the LpvVolume that
    // village_slime_offset_m's path is checked to stay inside.
    auto node = node_named(name, scene, "slime");
    BRUME_TRY(node);
    a.translations.push_back({*node, scene.nodes[static_cast<std::size_t>(*node)].local.translation_m, village_slime_offset_m});
  }
  return a;
}

glm::vec3 translation_at(const NodeTranslationTrack& track, double time_s) {
  return track.rest_m + track.offset_m(time_s);
}

MeshData slime_mesh_at(const SlimeMeshTrack& track, double time_s) {
  Primitive p = polygonise_slime(SlimeField(track.seed, track.balls), time_s, track.resolution);
  p.material = track.material;
  MeshData m;
  m.name = "slime";
  m.primitives.push_back(std::move(p));
  return m;
}

}  // namespace brume::scene

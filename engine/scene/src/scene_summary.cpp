// scene_summary_json: counts of what a SceneData holds, for `--info` and for humans comparing scenes.
#include "brume/scene/scene_summary.hpp"

#include <nlohmann/json.hpp>

namespace brume::scene {

std::string scene_summary_json(const SceneData& s) {
  std::size_t primitives = 0, vertices = 0, triangles = 0;
  for (const MeshData& m : s.meshes) {
    primitives += m.primitives.size();
    for (const Primitive& p : m.primitives) {
      vertices += p.positions.size();
      triangles += p.triangle_count();
    }
  }
  // Triangles drawn, counting each node that instances a mesh (what a renderer pays for).
  std::size_t instanced_triangles = 0;
  for (const Node& n : s.nodes) {
    if (n.mesh < 0) continue;
    for (const Primitive& p : s.meshes[static_cast<std::size_t>(n.mesh)].primitives) instanced_triangles += p.triangle_count();
  }
  std::size_t point = 0, spot = 0, directional = 0;
  for (const Light& l : s.lights) {
    if (std::holds_alternative<PointLight>(l.value)) ++point;
    else if (std::holds_alternative<SpotLight>(l.value)) ++spot;
    else ++directional;
  }
  std::size_t translucent = 0;
  for (const Material& m : s.materials) translucent += m.translucent ? 1 : 0;

  nlohmann::ordered_json j;
  j["name"] = s.name;
  // What instantiate() creates: one entity per node and one per scene-level volume.
  j["entities"] = s.nodes.size() + s.media.size() + s.lpv_volumes.size() + s.cloud_volumes.size();
  j["nodes"] = s.nodes.size();
  j["meshes"] = s.meshes.size();
  j["primitives"] = primitives;
  j["vertices"] = vertices;
  j["triangles"] = triangles;
  j["instanced_triangles"] = instanced_triangles;
  j["lights"] = {{"point", point}, {"spot", spot}, {"directional", directional}};
  j["materials"] = s.materials.size();
  j["translucent_materials"] = translucent;
  j["textures"] = s.textures.size();
  j["images"] = s.images.size();
  j["cameras"] = s.cameras.size();
  j["media"] = {{"participating", s.media.size()}, {"lpv", s.lpv_volumes.size()}, {"cloud", s.cloud_volumes.size()}};
  j["grids"] = s.grids.size();
  j["sky"] = s.sky.has_value();
  return j.dump(2);
}

}  // namespace brume::scene

// instantiate() and drive_camera(): the only code of engine/scene that knows the ECS.
#include "brume/scene/instantiate.hpp"

#include "brume/scene/camera_path_system.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/mesh_renderer.hpp"

namespace brume::scene {

Result<InstantiatedScene> instantiate(const SceneData& scene, ecs::Registry& registry) {
  BRUME_TRY(validate(scene));
  InstantiatedScene out;
  out.nodes.reserve(scene.nodes.size());
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& n = scene.nodes[i];
    const ecs::Entity e = registry.create();
    registry.emplace<Transform>(e, n.local);
    // Parents come first in SceneData, so the parent's entity already exists.
    registry.emplace<SceneNode>(e, SceneNode{n.parent == kNone ? ecs::Entity{} : out.nodes[static_cast<std::size_t>(n.parent)],
                                             static_cast<std::int32_t>(i), n.name});
    if (n.mesh != kNone) registry.emplace<MeshRenderer>(e, MeshRenderer{static_cast<std::uint32_t>(n.mesh), true});
    if (n.camera != kNone) registry.emplace<Camera>(e, scene.cameras[static_cast<std::size_t>(n.camera)]);
    if (n.light != kNone) {
      std::visit([&](const auto& l) { registry.emplace<std::decay_t<decltype(l)>>(e, l); },
                 scene.lights[static_cast<std::size_t>(n.light)].value);
    }
    out.nodes.push_back(e);
  }
  for (const ParticipatingMedium& m : scene.media) {
    out.media.push_back(registry.create());
    registry.emplace<ParticipatingMedium>(out.media.back(), m);
  }
  for (const LpvVolume& v : scene.lpv_volumes) {
    out.media.push_back(registry.create());
    registry.emplace<LpvVolume>(out.media.back(), v);
  }
  for (const CloudVolume& c : scene.cloud_volumes) {
    out.media.push_back(registry.create());
    registry.emplace<CloudVolume>(out.media.back(), c);
    // The grid travels with the volume, so a module reads the cloud from the registry alone.
    if (c.density_grid >= 0 && static_cast<std::size_t>(c.density_grid) < scene.grids.size())
      registry.emplace<DensityGrid>(out.media.back(), scene.grids[static_cast<std::size_t>(c.density_grid)]);
  }
  if (scene.sky) {
    out.sky = registry.create();
    registry.emplace<Sky>(out.sky, *scene.sky);
  }
  return out;
}

void drive_camera(CameraPathPlayer& player, ecs::Registry& registry, ecs::Entity camera) {
  player.step();
  player.apply(registry.get<Transform>(camera), registry.get<Camera>(camera));
}

}  // namespace brume::scene

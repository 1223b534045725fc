// HostWorld: the minimal host's own entity store, and how it fills Brume's FrameView from it.
//
// A host engine keeps its scene in its own ECS; this one is a flat array of entities holding a
// world matrix and optional mesh, light and camera parts. Brume never sees it: each frame the host
// copies what the FrameView's columns need (docs/embedding.md), in its own entity order.
#pragma once

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <brume/brume.hpp>

namespace minimal_host {

struct HostEntity {
  glm::mat4 world{1.0f};                 // object -> world, metres
  std::int32_t mesh = -1;                // index into the GpuScene's meshes
  std::optional<brume::scene::Camera> camera;
  std::optional<std::variant<brume::scene::PointLight, brume::scene::SpotLight, brume::scene::DirectionalLight>> light;
};

struct HostWorld {
  std::vector<HostEntity> entities;
  std::optional<brume::scene::ParticipatingMedium> fog;
  std::optional<brume::scene::Sky> sky;
};

// The host's loader: one entity per SceneData node, world matrices by its own parent-first pass.
[[nodiscard]] HostWorld host_world_from(const brume::scene::SceneData& scene);

// Adds a cloud bank (CloudVolume over a soft 8x4x6 DensityGrid, 20 to 36 m ahead of the scene's
// first camera and above it) and a low unshadowed moon (a DirectionalLight, the cloud's light).
void add_cloud_bank(brume::scene::SceneData& scene);
// The host's side registry for the clouds module: one entity per CloudVolume with its DensityGrid.
[[nodiscard]] brume::Status add_cloud_components(const brume::scene::SceneData& scene, brume::ecs::Registry& registry);

// The first entity with a camera, or -1.
[[nodiscard]] std::int32_t first_camera(const HostWorld& world);

// Fills `out` (cleared first) for the camera entity `camera` at width x height pixels. Lights and
// draws go in entity order, each light type in its own columns. The renderer validates the result.
void fill_frame_view(const HostWorld& world, std::int32_t camera, std::uint32_t width, std::uint32_t height,
                     std::uint64_t frame, brume::render::FrameView& out);

}  // namespace minimal_host

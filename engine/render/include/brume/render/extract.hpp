// Extract: the one place that reads the ECS; copies cameras, lights, draws and the medium into a FrameView.
#pragma once

#include <cstdint>

#include "brume/base/error.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/render/frame_view.hpp"

namespace brume::render {

// Local -> world for every entity with a scene::Transform: parents (scene::SceneNode::parent)
// first, cycles and stale parents reported as errors. Writes (and adds) WorldTransform components.
Status update_world_transforms(ecs::Registry& registry);

struct ExtractDesc {
  ecs::Entity camera;  // an entity with scene::Camera and a WorldTransform
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint64_t frame = 0;
  double time_s = 0.0;
};

// Fills `out` (cleared first). Every light and medium is validated here, at the boundary: an
// invalid one is an Error naming the entity, component and field, and `out` is left cleared.
Status extract_frame(const ecs::Registry& registry, const ExtractDesc& desc, FrameView& out);

}  // namespace brume::render

// SceneLights: the blackboard entry of the frame's light buffer and tile grid (light_records.hpp).
#pragma once

#include <string_view>

#include "brume/graph/resource_handle.hpp"

namespace brume::render {

// Written by `scene-light-upload` (lights, std430 LightBufferHeader + LightRecord[]) and
// `scene-light-cull` (grid, LightGridHeader + tile lists, built from the scene depth). Read by
// `scene-lighting` and by any module pass that lights with them: bind lights at
// BRUME_SSBO_LIGHTS and grid at BRUME_SSBO_LIGHT_GRID (storage_read) and include lights.glsl.
// Units as in FrameView: metres, W/sr, W/m^2.
struct SceneLights {
  static constexpr std::string_view kBlackboardName = "scene-lights";
  graph::BufferHandle lights;
  graph::BufferHandle grid;
  // The surfaces' lists (`scene-light-cull-surfaces`, surface radii only) when a medium widens
  // `grid` with the media radii; otherwise the same buffer as grid. Same layout as grid.
  graph::BufferHandle surface_grid;
};

}  // namespace brume::render

// The core passes' blackboard entries: what modules read (G-buffer, depth) and write (scene colour).
#pragma once

#include <string_view>

#include "brume/graph/resource_handle.hpp"

namespace brume::render {

// Written by `scene-gbuffer`. depth: depth32f (window depth in [0,1]); normal: rgba16f (world
// normal xyz; w = the surface id of gbuffer_surface.hpp: 0 sky, 1 opaque, 2 + i translucent
// material i of GpuScene::translucent_materials()); albedo: rgba8 (kd rgb); specular:
// rgba16f (ks rgb, Phong exponent n in a); emission: rgba16f (emitted radiance rgb).
struct SceneGBuffer {
  static constexpr std::string_view kBlackboardName = "scene-gbuffer";
  graph::TextureHandle depth;
  graph::TextureHandle normal;
  graph::TextureHandle albedo;
  graph::TextureHandle specular;
  graph::TextureHandle emission;
};

// Linear HDR radiance of the frame (rgba16f, W/(sr m^2) in the scene's units). A module that
// computes the whole lit image (e.g. airlight: surfaces seen through fog plus the airlight)
// adds it; when none does, the core `scene-lighting` pass lights the G-buffer in clear air.
struct SceneColor {
  static constexpr std::string_view kBlackboardName = "scene-color";
  graph::TextureHandle color;
};

}  // namespace brume::render

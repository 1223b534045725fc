// C++ mirrors of the core std140 uniform blocks (render_common.glsl), with their sizes pinned.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "brume/render/shader_bindings.h"

namespace brume::render {

struct CameraBlock {
  glm::mat4 view_proj;
  glm::mat4 inv_view_proj;
  glm::vec4 camera_pos;  // xyz metres, w unused
  glm::vec4 viewport;    // width, height (pixels), near, far (metres)
};
static_assert(sizeof(CameraBlock) == 160, "CameraBlock must match std140 in render_common.glsl");

struct DrawBlock {
  glm::mat4 model;
  glm::mat4 normal_matrix;  // inverse transpose of model (upper 3x3 used)
  glm::vec4 kd;             // rgb
  glm::vec4 ks_n;           // rgb = ks, a = Phong exponent n
  glm::vec4 emission;       // rgb = emitted radiance, W/(sr m^2); w = surface id (gbuffer_surface.hpp)
};
static_assert(sizeof(DrawBlock) == 176, "DrawBlock must match std140 in gbuffer_common.glsl");

// `scene-lighting`'s pass block (lighting.frag).
struct LightingBlock {
  glm::vec4 extinction;   // xyz kt (1/m); w = 1: attenuate light between light and surface (medium + media module)
  glm::vec4 sky_zenith;   // rgb W/(m^2 sr); w = 1 when the scene has a Sky
  glm::vec4 sky_horizon;  // rgb W/(m^2 sr)
  glm::ivec4 flags;       // x = 1: ShadowMaps bound (some light has a map)
};
static_assert(sizeof(LightingBlock) == 64, "LightingBlock must match std140 in lighting.frag");

struct TonemapBlock {
  glm::vec4 params;  // x = exposure (multiplier), y = 1 for the ACES curve else Reinhard
};
static_assert(sizeof(TonemapBlock) == 16);

}  // namespace brume::render

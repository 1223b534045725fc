// HostTargets: the host's own colour and depth textures, into which Brume composites its media and clouds.
//
// In host-target mode (Renderer::render with HostTargets) the host has drawn and lit its geometry
// itself, into its own textures, and Brume adds only what lies between the eye and those surfaces:
// the media stage (airlight, light volumes) and the clouds stage. Brume does not draw the
// FrameView's draws into a G-buffer and does not run `scene-lighting`; it reads the host's depth
// as `SceneGBuffer.depth` (world points are rebuilt from it with the FrameView camera's
// `inv_view_proj`, so the camera must be the one the host drew its depth with), the host's colour
// as the first `SceneColor`, and writes the composed radiance back into the host's colour texture.
// Shadow maps are still Brume's: they are drawn from the FrameView's draws (the host uploads the
// geometry into the GpuScene for that), because light volumes build their meshes from them.
//
// Without a host G-buffer, `scene-host-gbuffer` derives one from the depth: surface id 1 (opaque)
// where depth < 1, 0 (sky) where nothing was drawn (depth 1, the cleared value); normal (0, 1, 0),
// albedo, specular and emission 0. Modules that contribute only to the surfaces stage (SSLPV,
// BRDF-SSS: they need the G-buffer's materials) are skipped. Modules with a media or clouds stage
// also get their surfaces-stage call (light volumes publish there which lights they take from the
// airlight); what they add onto surfaces there is scaled by the derived albedo, 0 (airlight-surface's Lp,a).
//
// Formats:
//   color: rgba16f or rgba32f, linear radiance W/(sr m^2) (the host's lit surfaces, before any
//          tone map), usage sampled | render_target; 2-D, one mip level, the renderer's size. The
//          media passes read it as the first SceneColor and write textures of their own (the
//          airlight's are rgba32f); `scene-host-composite` writes the last one back into it,
//          rounded to its format (rgba32f keeps every bit of the whole-frame mode's result).
//   depth: depth32f, window depth in [0, 1] under FrameView.camera.view_proj, cleared to 1 where
//          nothing was drawn; usage sampled; 2-D, one mip level, the renderer's size.
// On GL the host wraps its textures with rhi::gl::import_texture (brume/rhi/gl/texture_import.hpp);
// on the null device it creates them with Device::create_texture and fills them with update_texture
// (they stay the host's: Brume never destroys them). The frame graph imports both: they are never
// aliased or pooled, and the graph derives their barriers like any other resource's.
#pragma once

#include <cstdint>

#include "brume/base/error.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

struct HostTargets {
  rhi::TextureHandle color;
  rhi::TextureHandle depth;
  // Also tone-map the composed colour into Renderer::output() (as the whole-frame mode does); a
  // host with its own tone map leaves this off and reads its colour texture.
  bool tonemap_output = false;
};

// Fails naming the field (HostTargets.color / .depth) and what differs: a handle that is not a live
// texture of `device`, the type, size, format, mip levels or a missing usage.
[[nodiscard]] Status validate_host_targets(const rhi::Device& device, const HostTargets& targets, std::uint32_t width,
                                           std::uint32_t height);

}  // namespace brume::render

// The minimal host's frames in host-target mode: its own forward renderer draws, Brume adds the media.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <brume/brume.hpp>

#include "host_forward_renderer.hpp"
#include "host_world.hpp"

namespace minimal_host {

struct HostTargetFrame {
  std::vector<std::uint8_t> output;  // Brume's tone map of the composed colour, RGBA8, top row first
  std::vector<float> radiance;       // the host's colour texture after Brume, RGBA, bottom row first
};

// Draws `world` with `forward`, then lets `renderer` composite into the forward renderer's own
// textures (imported as `targets`). `fog` also attenuates the host's light-to-surface paths.
[[nodiscard]] brume::Result<HostTargetFrame> render_host_target_frame(brume::rhi::Device& device,
                                                                      brume::render::Renderer& renderer,
                                                                      HostForwardRenderer& forward,
                                                                      const brume::render::HostTargets& targets,
                                                                      const HostWorld& world,
                                                                      const brume::ecs::Registry& components,
                                                                      const brume::render::FrameView& view);

// The forward renderer's colour and depth as Brume textures (rhi::gl::import_texture).
[[nodiscard]] brume::Result<brume::render::HostTargets> import_host_targets(brume::rhi::Device& device,
                                                                            const HostForwardRenderer& forward);

}  // namespace minimal_host

// The minimal host's host-target frames: draw with its own renderer, import its textures, let Brume composite.
#include "host_target_frames.hpp"

namespace minimal_host {

brume::Result<brume::render::HostTargets> import_host_targets(brume::rhi::Device& device, const HostForwardRenderer& forward) {
  using brume::rhi::TextureUsage;
  auto color = brume::rhi::gl::import_texture(device, forward.color_texture(),
                                              {.name = "host-color", .format = brume::rhi::Format::rgba16f,
                                               .width = forward.width(), .height = forward.height(),
                                               .usage = TextureUsage::sampled | TextureUsage::render_target});
  BRUME_TRY(color);
  auto depth = brume::rhi::gl::import_texture(device, forward.depth_texture(),
                                              {.name = "host-depth", .format = brume::rhi::Format::depth32f,
                                               .width = forward.width(), .height = forward.height(),
                                               .usage = TextureUsage::sampled});
  if (!depth) {
    (void)device.destroy(*color);
    return depth.error();
  }
  return brume::render::HostTargets{.color = *color, .depth = *depth, .tonemap_output = true};
}

brume::Result<HostTargetFrame> render_host_target_frame(brume::rhi::Device& device, brume::render::Renderer& renderer,
                                                        HostForwardRenderer& forward,
                                                        const brume::render::HostTargets& targets,
                                                        const HostWorld& world, const brume::ecs::Registry& components,
                                                        const brume::render::FrameView& view) {
  forward.draw(world, view, view.medium.present);
  // The host's GL calls changed the context's state behind the device's cache.
  device.invalidate_state_cache();
  BRUME_TRY(renderer.render(components, view, targets));
  auto output = renderer.read_output_rgba8();
  BRUME_TRY(output);
  return HostTargetFrame{std::move(*output), forward.read_color()};
}

}  // namespace minimal_host

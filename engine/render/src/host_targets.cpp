// validate_host_targets: the host's colour and depth textures checked against the renderer before a frame uses them.
#include "brume/render/host_targets.hpp"

#include <string_view>
#include <utility>

#include "brume/render/render_error.hpp"
#include "brume/rhi/format.hpp"

namespace brume::render {
namespace {

Status check_target(const rhi::Device& device, rhi::TextureHandle h, std::string_view field, rhi::Format format,
                    rhi::Format alt_format, std::string_view formats, rhi::TextureUsage usage, std::uint32_t width,
                    std::uint32_t height) {
  const rhi::TextureInfo* t = device.texture_info(h);
  if (t == nullptr) return make_error(RenderErrc::missing_input, "HostTargets.{}: not a live texture of this device", field);
  if (t->type != rhi::TextureType::tex2d || t->mip_levels != 1 || t->depth_or_layers != 1)
    return make_error(RenderErrc::unsupported_format, "HostTargets.{} '{}': must be a 2-D texture with one mip level", field,
                      t->name);
  if (t->width != width || t->height != height)
    return make_error(RenderErrc::frame_view_mismatch, "HostTargets.{} '{}': is {}x{} but the renderer is {}x{}", field,
                      t->name, t->width, t->height, width, height);
  if (t->format != format && t->format != alt_format)
    return make_error(RenderErrc::unsupported_format, "HostTargets.{} '{}': format is {}, must be {}", field, t->name,
                      rhi::to_string(t->format), formats);
  for (const auto& [bit, label] : {std::pair{rhi::TextureUsage::sampled, "sampled"},
                                   std::pair{rhi::TextureUsage::render_target, "render_target"}})
    if (has(usage, bit) && !has(t->usage, bit))
      return make_error(RenderErrc::unsupported_format, "HostTargets.{} '{}': usage lacks {}", field, t->name, label);
  return {};
}

}  // namespace

Status validate_host_targets(const rhi::Device& device, const HostTargets& targets, std::uint32_t width,
                             std::uint32_t height) {
  BRUME_TRY(check_target(device, targets.color, "color", rhi::Format::rgba16f, rhi::Format::rgba32f, "rgba16f or rgba32f",
                         rhi::TextureUsage::sampled | rhi::TextureUsage::render_target, width, height));
  BRUME_TRY(check_target(device, targets.depth, "depth", rhi::Format::depth32f, rhi::Format::depth32f, "depth32f",
                         rhi::TextureUsage::sampled, width, height));
  if (targets.color == targets.depth)
    return make_error(RenderErrc::invalid_desc, "HostTargets.depth: is the same texture as HostTargets.color");
  return {};
}

}  // namespace brume::render

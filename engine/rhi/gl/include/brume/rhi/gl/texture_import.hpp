// import_texture: wraps a texture the host created on its own GL context as an rhi::TextureHandle.
//
// A host that embeds Brume keeps its render targets (its colour and depth textures) and hands
// them to Brume by GL name. The handle is validated like any texture (usages are checked against
// `desc.usage` on every bind), and the GL object is checked against `desc` once, here: it must be
// a texture of `desc.type` whose mip level 0 is `desc.width` x `desc.height` in `desc.format`'s
// internal format, with at least `desc.mip_levels` levels. Brume never deletes the GL object:
// Device::destroy of the handle only forgets it, and the host deletes its texture after that.
// The host keeps the texture alive and unchanged in size and format while the handle lives.
#pragma once

#include <cstdint>

#include "brume/base/error.hpp"
#include "brume/rhi/device.hpp"

namespace brume::rhi::gl {

// Fails with texture_import naming the field that differs (type, width, height, format,
// mip_levels), or when `gl_name` is not a texture or `device` is not a GL device; then nothing
// is recorded. The device's context must be current.
[[nodiscard]] Result<TextureHandle> import_texture(Device& device, std::uint32_t gl_name, const TextureDesc& desc);

}  // namespace brume::rhi::gl

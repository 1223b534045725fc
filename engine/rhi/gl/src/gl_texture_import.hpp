// The check of a host's GL texture against the TextureDesc it is imported with (GlDevice's backend).
#pragma once

#include "brume/base/error.hpp"
#include "gl_device_impl.hpp"

namespace brume::rhi::gl {

// The GlTexture record of host texture `name` (not owned), or texture_import naming the first
// field of `desc` the GL object differs in.
[[nodiscard]] Result<GlTexture> check_host_texture(GLuint name, const TextureDesc& desc);

}  // namespace brume::rhi::gl

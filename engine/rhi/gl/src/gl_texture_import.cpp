// import_texture: a host's GL texture checked against its TextureDesc and recorded as a device texture.
#include "brume/rhi/gl/texture_import.hpp"

#include "brume/rhi/errors.hpp"
#include "brume/rhi/format.hpp"
#include "gl_texture_import.hpp"

namespace brume::rhi::gl {

Result<GlTexture> check_host_texture(GLuint name, const TextureDesc& d) {
  const auto what = d.name.empty() ? std::string_view("<unnamed>") : d.name;
  // glIsTexture first: the DSA queries below raise a GL error on a name that is not a texture.
  if (glIsTexture(name) != GL_TRUE)
    return rhi_error(ErrorCode::texture_import, "import_texture '{}': GL name {} is not a texture", what, name);
  GLint target = 0;
  glGetTextureParameteriv(name, GL_TEXTURE_TARGET, &target);
  if (static_cast<GLenum>(target) != gl_target(d.type))
    return rhi_error(ErrorCode::texture_import, "import_texture '{}': TextureDesc.type wants GL target {:#x} but GL texture {} has target {:#x}",
                     what, gl_target(d.type), name, target);
  GLint w = 0, h = 0, internal = 0, levels = 0;
  glGetTextureLevelParameteriv(name, 0, GL_TEXTURE_WIDTH, &w);
  glGetTextureLevelParameteriv(name, 0, GL_TEXTURE_HEIGHT, &h);
  glGetTextureLevelParameteriv(name, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
  glGetTextureParameteriv(name, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
  if (static_cast<std::uint32_t>(w) != d.width)
    return rhi_error(ErrorCode::texture_import, "import_texture '{}': TextureDesc.width = {} but GL texture {} is {} wide", what,
                     d.width, name, w);
  if (static_cast<std::uint32_t>(h) != d.height)
    return rhi_error(ErrorCode::texture_import, "import_texture '{}': TextureDesc.height = {} but GL texture {} is {} high",
                     what, d.height, name, h);
  const GlFormat f = gl_format(d.format);
  if (static_cast<GLenum>(internal) != f.internal)
    return rhi_error(ErrorCode::texture_import,
                     "import_texture '{}': TextureDesc.format = {} (GL {:#x}) but GL texture {} has internal format {:#x}",
                     what, to_string(d.format), f.internal, name, internal);
  // A mutable texture (glTexImage2D) reports 0 immutable levels: its level 0 is what was checked.
  if (levels != 0 && static_cast<std::uint32_t>(levels) < d.mip_levels)
    return rhi_error(ErrorCode::texture_import, "import_texture '{}': TextureDesc.mip_levels = {} but GL texture {} has {}",
                     what, d.mip_levels, name, levels);
  if (levels == 0 && d.mip_levels != 1)
    return rhi_error(ErrorCode::texture_import,
                     "import_texture '{}': TextureDesc.mip_levels = {} but GL texture {} is mutable (only level 0 is checked)",
                     what, d.mip_levels, name);
  return GlTexture{name, gl_target(d.type), f, false};
}

Result<TextureHandle> GlDevice::import_texture(GLuint name, const TextureDesc& desc) {
  pending_import_ = name;
  auto h = create_texture(desc);
  pending_import_ = 0;
  return h;
}

Result<TextureHandle> import_texture(Device& device, std::uint32_t gl_name, const TextureDesc& desc) {
  auto* gl = dynamic_cast<GlDevice*>(&device);
  if (gl == nullptr)
    return rhi_error(ErrorCode::texture_import, "import_texture '{}': the device is '{}', not a GL device", desc.name,
                     device.backend_name());
  if (gl_name == 0)
    return rhi_error(ErrorCode::texture_import, "import_texture '{}': GL name 0 is not a texture", desc.name);
  return gl->import_texture(gl_name, desc);
}

}  // namespace brume::rhi::gl

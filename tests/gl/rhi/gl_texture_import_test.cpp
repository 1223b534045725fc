// Importing a host's GL texture: the handle names the host's object (what either side writes, the
// other reads), destroy leaves the object to the host, and a texture that differs from its
// TextureDesc in kind, size, format or levels is refused with texture_import naming the field.
#include <glad/gl.h>

#include <string>
#include <vector>

#include "brume/rhi/gl/texture_import.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "gl_rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

GLuint host_texture_2d(GLenum internal, GLsizei w, GLsizei h, GLsizei levels = 1) {
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, levels, internal, w, h);
  return t;
}

}  // namespace

TEST_CASE("An imported host texture is the host's object: writes through either side are seen by the other", "[gl][rhi]") {
  auto dev = make_gl_device();
  const GLuint name = host_texture_2d(GL_RGBA32F, 4, 2);
  // The host writes its texture with its own GL call.
  std::vector<float> host_texels(4 * 2 * 4);
  for (std::size_t i = 0; i < host_texels.size(); ++i) host_texels[i] = 0.25f * static_cast<float>(i);
  glTextureSubImage2D(name, 0, 0, 0, 4, 2, GL_RGBA, GL_FLOAT, host_texels.data());
  auto h = gl::import_texture(*dev, name, {.name = "host-color", .format = Format::rgba32f, .width = 4, .height = 2,
                                           .usage = TextureUsage::sampled | TextureUsage::render_target});
  INFO((h.ok() ? std::string() : h.error().message));
  REQUIRE(h.ok());
  CHECK(as_vector<float>(dev->read_texture(*h)) == host_texels);
  // Brume writes through the handle; the host reads its own object.
  std::vector<float> brume_texels(host_texels.rbegin(), host_texels.rend());
  REQUIRE(dev->update_texture(*h, {}, std::as_bytes(std::span(brume_texels))).ok());
  std::vector<float> seen(brume_texels.size());
  glGetTextureImage(name, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(seen.size() * sizeof(float)), seen.data());
  CHECK(seen == brume_texels);
  // Destroying the handle forgets it and leaves the GL texture to the host.
  REQUIRE(dev->destroy(*h).ok());
  CHECK(dev->texture_info(*h) == nullptr);
  CHECK(glIsTexture(name) == GL_TRUE);
  glDeleteTextures(1, &name);
  CHECK(glIsTexture(name) == GL_FALSE);
}

BRUME_RHI_ERROR_TEST(texture_import, "texture_import: a host texture unlike its TextureDesc is refused naming the field",
                     "[gl][rhi]") {
  auto dev = make_gl_device();
  const GLuint color = host_texture_2d(GL_RGBA16F, 8, 4);
  const GLuint mipped = host_texture_2d(GL_RGBA16F, 8, 4, 2);
  GLuint array = 0;
  glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &array);
  glTextureStorage3D(array, 1, GL_RGBA16F, 8, 4, 2);
  const TextureDesc ok{.name = "host", .format = Format::rgba16f, .width = 8, .height = 4,
                       .usage = TextureUsage::sampled | TextureUsage::render_target};
  REQUIRE(gl::import_texture(*dev, color, ok).ok());
  struct Bad {
    const char* what;
    GLuint name;
    TextureDesc desc;
    const char* message;
  };
  TextureDesc wide = ok, tall = ok, ldr = ok, levels = ok, layered = ok;
  wide.width = 9;
  tall.height = 5;
  ldr.format = Format::rgba8;
  levels.mip_levels = 3;
  layered.type = TextureType::tex2d;
  const std::vector<Bad> bad = {
      {"width", color, wide, "TextureDesc.width = 9 but GL texture"},
      {"height", color, tall, "TextureDesc.height = 5 but GL texture"},
      {"format", color, ldr, "TextureDesc.format = rgba8"},
      {"mip levels", mipped, levels, "TextureDesc.mip_levels = 3 but GL texture"},
      {"target", array, layered, "TextureDesc.type wants GL target"},
      {"not a texture", 987654u, ok, "GL name 987654 is not a texture"},
      {"name 0", 0u, ok, "GL name 0 is not a texture"},
  };
  for (const Bad& b : bad) {
    INFO(b.what);
    auto r = gl::import_texture(*dev, b.name, b.desc);
    REQUIRE_FALSE(r.ok());
    INFO(r.error().message);
    CHECK(code_of(r) == ErrorCode::texture_import);
    CHECK(r.error().message.find(b.message) != std::string::npos);
  }
  // A device that is not GL has no GL texture to wrap.
  auto null = create_null_device({});
  auto r = gl::import_texture(*null, color, ok);
  REQUIRE_FALSE(r.ok());
  CHECK(code_of(r) == ErrorCode::texture_import);
  CHECK(r.error().message.find("not a GL device") != std::string::npos);
  const GLuint names[] = {color, mipped, array};
  glDeleteTextures(3, names);
}

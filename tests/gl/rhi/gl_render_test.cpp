// GL device on llvmpipe: render-to-texture, compute with SSBO and images, blending, 3-D sampling, depth clamp, MRT.
#include <array>
#include <cmath>

#include <glad/gl.h>

#include "brume/rhi/test/rhi_test_shaders.hpp"
#include "gl_rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

using Vec4 = std::array<float, 4>;

constexpr std::string_view kConstFrag =
    "#version 450 core\n"
    "layout(std140, binding = 0) uniform C { vec4 value; };\n"
    "out vec4 color;\n"
    "void main() { color = value; }\n";

ShaderHandle fullscreen_shader(Device& dev, std::string_view name, std::string_view frag) {
  return must(dev.create_shader({.name = name,
                                 .vertex = {test_shaders::fullscreen_vert, test_shaders::fullscreen_vert_files},
                                 .fragment = {frag, {}}}));
}

FramebufferHandle single_target(Device& dev, TextureHandle color, TextureHandle depth = {}) {
  FramebufferDesc fd{.name = "fb"};
  fd.colors[0] = {color};
  fd.depth = {depth};
  return must(dev.create_framebuffer(fd));
}

}  // namespace

TEST_CASE("Render to an RGBA32F texture and read back the closed-form gradient", "[gl][rhi]") {
  // gl_FragCoord.xy is the pixel centre (x + 0.5, y + 0.5); dividing by the size 64 x 32 is exact in
  // float (power-of-two denominators), so every texel must match exactly.
  auto dev = make_gl_device();
  constexpr std::uint32_t w = 64, h = 32;
  const TextureHandle tex = must(dev->create_texture({.name = "grad", .format = Format::rgba32f, .width = w,
                                                      .height = h, .usage = TextureUsage::render_target}));
  const FramebufferHandle fb = single_target(*dev, tex);
  const ShaderHandle sh = fullscreen_shader(*dev, "gradient", test_shaders::gradient_frag);
  const PipelineHandle p = must(dev->create_graphics_pipeline({.name = "gradient", .shader = sh}));
  CommandList cl("gradient");
  cl.begin_render_pass({.framebuffer = fb});
  cl.bind_pipeline(p);
  cl.push_uniforms(0, Vec4{float(w), float(h), 0.0f, 0.0f});
  cl.push_uniforms(1, Vec4{0.0f, 0.0f, 0.0f, 0.0f});
  cl.draw(3);
  cl.end_render_pass();
  must_submit(*dev, cl);
  const auto px = as_vector<float>(dev->read_texture(tex));
  REQUIRE(px.size() == w * h * 4);
  std::size_t wrong = 0;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const float* p4 = &px[(y * w + x) * 4];
      wrong += p4[0] != (float(x) + 0.5f) / float(w) || p4[1] != (float(y) + 0.5f) / float(h) || p4[2] != 0.25f ||
               p4[3] != 1.0f;
    }
  CHECK(wrong == 0);
  // A sub-region readback is the same texels (packing: x fastest, then y).
  const auto sub = as_vector<float>(dev->read_texture(tex, {.x = 10, .y = 20, .width = 2, .height = 1}));
  REQUIRE(sub.size() == 8);
  CHECK(sub[0] == 10.5f / 64.0f);
  CHECK(sub[4] == 11.5f / 64.0f);
  CHECK(sub[1] == 20.5f / 32.0f);
}

TEST_CASE("Compute reads an SSBO, writes an r32ui image, a second pass loads it back into an SSBO", "[gl][rhi]") {
  // Integer work: exact. Pass 1: img[x, y] = in[y * 16 + x] * 3 + 1. Pass 2: out[i] = imageLoad + i.
  auto dev = make_gl_device();
  constexpr std::uint32_t n = 16;
  std::vector<std::uint32_t> in(n * n);
  for (std::uint32_t i = 0; i < in.size(); ++i) in[i] = i * 7u + 5u;
  const BufferHandle bin = must(dev->create_buffer(
      {.name = "in", .size = in.size() * 4, .usage = BufferUsage::storage, .initial_data = bytes_of(in)}));
  const BufferHandle bout = must(dev->create_buffer({.name = "out", .size = in.size() * 4, .usage = BufferUsage::storage}));
  const TextureHandle img = must(dev->create_texture(
      {.name = "img", .format = Format::r32ui, .width = n, .height = n, .usage = TextureUsage::storage}));
  const ShaderHandle write = must(dev->create_shader(
      {.name = "write",
       .compute = {"#version 450 core\nlayout(local_size_x = 8, local_size_y = 8) in;\n"
                   "layout(std430, binding = 0) readonly buffer In { uint v[]; };\n"
                   "layout(r32ui, binding = 0) uniform writeonly uimage2D img;\n"
                   "void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy);\n"
                   "  imageStore(img, p, uvec4(v[p.y * 16 + p.x] * 3u + 1u)); }\n",
                   {}}}));
  const ShaderHandle read = must(dev->create_shader(
      {.name = "read",
       .compute = {"#version 450 core\nlayout(local_size_x = 8, local_size_y = 8) in;\n"
                   "layout(std430, binding = 1) writeonly buffer Out { uint o[]; };\n"
                   "layout(r32ui, binding = 1) uniform readonly uimage2D img;\n"
                   "void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); uint i = uint(p.y * 16 + p.x);\n"
                   "  o[i] = imageLoad(img, p).x + i; }\n",
                   {}}}));
  const PipelineHandle pw = must(dev->create_compute_pipeline({.name = "write", .shader = write}));
  const PipelineHandle pr = must(dev->create_compute_pipeline({.name = "read", .shader = read}));
  CommandList cl("compute");
  cl.bind_pipeline(pw);
  cl.bind_storage_buffer(0, bin, 0, 0, StorageAccess::read_only);
  cl.bind_image(0, img, 0, ImageAccess::write_only);
  cl.dispatch(2, 2);
  cl.barrier(BarrierFlags::image);
  cl.bind_pipeline(pr);
  cl.bind_storage_buffer(1, bout);
  cl.bind_image(1, img, 0, ImageAccess::read_only);
  cl.dispatch(2, 2);
  must_submit(*dev, cl);
  const auto out = as_vector<std::uint32_t>(dev->read_buffer(bout));
  const auto image = as_vector<std::uint32_t>(dev->read_texture(img));
  std::size_t wrong = 0;
  for (std::uint32_t i = 0; i < n * n; ++i) {
    wrong += image[i] != in[i] * 3u + 1u;
    wrong += out[i] != in[i] * 3u + 1u + i;
  }
  CHECK(wrong == 0);
}

TEST_CASE("Additive blending into RGBA32F sums unclamped values exactly", "[gl][rhi]") {
  // Three draws of constants (0.25, 1.5, 100), (-2, 3, 0.5), (0, 0, 1024) after a clear to
  // (1, 1, 1, 1): float blending is unclamped, and these sums are exact in binary32.
  auto dev = make_gl_device();
  const TextureHandle tex = must(dev->create_texture(
      {.name = "acc", .format = Format::rgba32f, .width = 16, .height = 16, .usage = TextureUsage::render_target}));
  const FramebufferHandle fb = single_target(*dev, tex);
  const ShaderHandle sh = fullscreen_shader(*dev, "const", kConstFrag);
  const PipelineHandle p = must(dev->create_graphics_pipeline(
      {.name = "add", .shader = sh, .blend = {BlendMode::additive}}));
  CommandList cl("additive");
  RenderPassDesc pass{.framebuffer = fb};
  pass.colors[0] = {LoadOp::clear, {1.0f, 1.0f, 1.0f, 1.0f}};
  cl.begin_render_pass(pass);
  cl.bind_pipeline(p);
  cl.push_uniforms(1, Vec4{0.0f, 0.0f, 0.0f, 0.0f});
  for (const Vec4& v : {Vec4{0.25f, 1.5f, 100.0f, 0.0f}, Vec4{-2.0f, 3.0f, 0.5f, 1.0f}, Vec4{0.0f, 0.0f, 1024.0f, 2.0f}}) {
    cl.push_uniforms(0, v);
    cl.draw(3);
  }
  cl.end_render_pass();
  must_submit(*dev, cl);
  const auto px = as_vector<float>(dev->read_texture(tex));
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < 16 * 16; ++i)
    wrong += px[4 * i] != -0.75f || px[4 * i + 1] != 5.5f || px[4 * i + 2] != 1125.5f || px[4 * i + 3] != 4.0f;
  CHECK(wrong == 0);
}

TEST_CASE("A 3-D texture of a linear function samples back that function under trilinear filtering", "[gl][rhi]") {
  // f(x, y, z) = x + 2y + 4z at texel centres. Trilinear interpolation reproduces a linear
  // function exactly inside the texel-centre lattice; sample points sit on 1/8-texel fractions,
  // which 8-bit filter weights (the least GL hardware uses) represent exactly. Tolerance 1e-4
  // covers float rounding of the weights' products (values up to 28).
  auto dev = make_gl_device();
  constexpr std::uint32_t n = 4;
  std::vector<float> data;
  for (std::uint32_t z = 0; z < n; ++z)
    for (std::uint32_t y = 0; y < n; ++y)
      for (std::uint32_t x = 0; x < n; ++x) data.push_back(float(x) + 2.0f * float(y) + 4.0f * float(z));
  const TextureHandle vol = must(dev->create_texture(
      {.name = "vol", .type = TextureType::tex3d, .format = Format::r32f, .width = n, .height = n, .depth_or_layers = n}));
  REQUIRE(dev->update_texture(vol, {}, bytes_of(data)).ok());
  const SamplerHandle smp = must(dev->create_sampler({.name = "trilinear"}));
  // 64 sample points in texel units (t = texel-centre coordinates), passed through an SSBO.
  std::vector<float> pts;
  for (int i = 0; i < 64; ++i) {
    pts.push_back(float(i % 4) * 0.875f + 0.125f * float(i % 3));       // in [0, 2.875]
    pts.push_back(float((i / 4) % 4) * 0.75f + 0.25f);                    // in [0.25, 2.5]
    pts.push_back(float(i / 16) * 0.625f + 0.25f);                        // in [0.25, 2.125]
    pts.push_back(0.0f);
  }
  const BufferHandle bp = must(dev->create_buffer(
      {.name = "pts", .size = pts.size() * 4, .usage = BufferUsage::storage, .initial_data = bytes_of(pts)}));
  const BufferHandle bo = must(dev->create_buffer({.name = "out", .size = 64 * 4, .usage = BufferUsage::storage}));
  const ShaderHandle cs = must(dev->create_shader(
      {.name = "sample3d",
       .compute = {"#version 450 core\nlayout(local_size_x = 64) in;\n"
                   "layout(std430, binding = 0) readonly buffer P { vec4 p[]; };\n"
                   "layout(std430, binding = 1) writeonly buffer O { float o[]; };\n"
                   "layout(binding = 0) uniform sampler3D vol;\n"
                   "void main() { uint i = gl_GlobalInvocationID.x;\n"
                   "  o[i] = texture(vol, (p[i].xyz + 0.5) / 4.0).r; }\n",
                   {}}}));
  const PipelineHandle pipe = must(dev->create_compute_pipeline({.name = "sample3d", .shader = cs}));
  CommandList cl("sample");
  cl.bind_pipeline(pipe);
  cl.bind_storage_buffer(0, bp, 0, 0, StorageAccess::read_only);
  cl.bind_storage_buffer(1, bo);
  cl.bind_texture(0, vol, smp);
  cl.dispatch(1);
  must_submit(*dev, cl);
  const auto out = as_vector<float>(dev->read_buffer(bo));
  float worst = 0.0f;
  for (int i = 0; i < 64; ++i) {
    const float want = pts[4 * i] + 2.0f * pts[4 * i + 1] + 4.0f * pts[4 * i + 2];
    worst = std::max(worst, std::fabs(out[i] - want));
  }
  INFO("worst |sample - f| = " << worst);
  CHECK(worst <= 1e-4f);
  // Nearest filtering picks the containing texel: proves the test is sensitive to filtering.
  const SamplerHandle nearest = must(dev->create_sampler({.min_filter = Filter::nearest, .mag_filter = Filter::nearest}));
  CommandList cl2("nearest");
  cl2.barrier(BarrierFlags::storage_buffer);  // its stores into `out` follow the first list's
  cl2.bind_pipeline(pipe);
  cl2.bind_storage_buffer(0, bp, 0, 0, StorageAccess::read_only);
  cl2.bind_storage_buffer(1, bo);
  cl2.bind_texture(0, vol, nearest);
  cl2.dispatch(1);
  must_submit(*dev, cl2);
  const auto near = as_vector<float>(dev->read_buffer(bo));
  // Point 1 is (1, 0.25, 0.25); in texel units +0.5 that is (1.5, 0.75, 0.75), inside texel
  // (1, 0, 0), so nearest gives f = 1, while trilinear gave 1 + 0.5 + 1 = 2.5.
  CHECK(near[1] == 1.0f);
  CHECK(out[1] == Approx(2.5f).margin(1e-4));
}

TEST_CASE("Depth clamp keeps geometry beyond the far plane, clipping removes it", "[gl][rhi]") {
  // The triangle sits at NDC z = 1.5 (beyond far). Without clamp it is clipped: the target keeps
  // its clear colour. With clamp it is drawn and its depth is clamped to the far value 1.0 (the
  // depth target is cleared to 0.5 and the depth test is "always").
  auto dev = make_gl_device();
  const TextureHandle color = must(dev->create_texture(
      {.name = "c", .format = Format::rgba32f, .width = 8, .height = 8, .usage = TextureUsage::render_target}));
  const TextureHandle depth = must(dev->create_texture(
      {.name = "z", .format = Format::depth32f, .width = 8, .height = 8, .usage = TextureUsage::render_target}));
  const FramebufferHandle fb = single_target(*dev, color, depth);
  const ShaderHandle sh = fullscreen_shader(*dev, "const", kConstFrag);
  for (bool clamp : {false, true}) {
    const PipelineHandle p = must(dev->create_graphics_pipeline(
        {.name = "far", .shader = sh,
         .depth = {.test = true, .write = true, .compare = CompareOp::always, .clamp = clamp}}));
    CommandList cl("depth clamp");
    RenderPassDesc pass{.framebuffer = fb, .depth_op = LoadOp::clear, .clear_depth = 0.5f};
    pass.colors[0] = {LoadOp::clear, {0.0f, 0.0f, 0.0f, 0.0f}};
    cl.begin_render_pass(pass);
    cl.bind_pipeline(p);
    cl.push_uniforms(0, Vec4{1.0f, 2.0f, 3.0f, 4.0f});
    cl.push_uniforms(1, Vec4{1.5f, 0.0f, 0.0f, 0.0f});
    cl.draw(3);
    cl.end_render_pass();
    must_submit(*dev, cl);
    const auto c = as_vector<float>(dev->read_texture(color));
    const auto z = as_vector<float>(dev->read_texture(depth));
    INFO("clamp = " << clamp);
    CHECK(c[0] == (clamp ? 1.0f : 0.0f));
    CHECK(c[4 * 63 + 3] == (clamp ? 4.0f : 0.0f));
    CHECK(z[0] == (clamp ? 1.0f : 0.5f));
    CHECK(z[63] == (clamp ? 1.0f : 0.5f));
  }
}

TEST_CASE("MRT: one draw writes a different constant into each of 8 colour targets", "[gl][rhi]") {
  auto dev = make_gl_device();
  std::string frag = "#version 450 core\n";
  for (int i = 0; i < 8; ++i) frag += fmt::format("layout(location = {}) out vec4 o{};\n", i, i);
  frag += "void main() {\n";
  for (int i = 0; i < 8; ++i) frag += fmt::format("  o{} = vec4({}.0, {}.5, -{}.0, 1.0);\n", i, i, i, i);
  frag += "}\n";
  const ShaderHandle sh = fullscreen_shader(*dev, "mrt", frag);
  FramebufferDesc fd{.name = "mrt"};
  std::array<TextureHandle, 8> targets;
  for (std::uint32_t i = 0; i < 8; ++i) {
    targets[i] = must(dev->create_texture({.name = "t", .format = i % 2 ? Format::rgba16f : Format::rgba32f,
                                           .width = 4, .height = 4, .usage = TextureUsage::render_target}));
    fd.colors[i] = {targets[i]};
  }
  const FramebufferHandle fb = must(dev->create_framebuffer(fd));
  const PipelineHandle p = must(dev->create_graphics_pipeline({.name = "mrt", .shader = sh, .color_targets = 8}));
  CommandList cl("mrt");
  cl.begin_render_pass({.framebuffer = fb});
  cl.bind_pipeline(p);
  cl.push_uniforms(1, Vec4{0.0f, 0.0f, 0.0f, 0.0f});
  cl.draw(3);
  cl.end_render_pass();
  must_submit(*dev, cl);
  for (std::uint32_t i = 0; i < 8; ++i) {
    INFO("target " << i);
    // i, i + 0.5 and -i are exact in binary16 for i < 8, so 16F targets compare exactly too.
    Vec4 got{};
    if (i % 2) {
      const auto h = as_vector<std::uint16_t>(dev->read_texture(targets[i], {.width = 1, .height = 1}));
      for (int c = 0; c < 4; ++c) got[c] = half_to_float(h[c]);
    } else {
      const auto f = as_vector<float>(dev->read_texture(targets[i], {.width = 1, .height = 1}));
      for (int c = 0; c < 4; ++c) got[c] = f[c];
    }
    CHECK(got[0] == float(i));
    CHECK(got[1] == float(i) + 0.5f);
    CHECK(got[2] == -float(i));
    CHECK(got[3] == 1.0f);
  }
}

TEST_CASE("After foreign GL calls, invalidate_state_cache() makes the device re-apply its state", "[gl][rhi]") {
  // Foreign code binds another program and enables blending behind the cache's back; after
  // invalidation the next pass must still write exactly the constant (replace, not blend).
  auto dev = make_gl_device();
  const TextureHandle tex = must(dev->create_texture(
      {.name = "t", .format = Format::rgba32f, .width = 4, .height = 4, .usage = TextureUsage::render_target}));
  const FramebufferHandle fb = single_target(*dev, tex);
  const ShaderHandle sh = fullscreen_shader(*dev, "const", kConstFrag);
  const PipelineHandle p = must(dev->create_graphics_pipeline({.name = "replace", .shader = sh}));
  const auto draw = [&](float v) {
    CommandList cl("draw");
    RenderPassDesc pass{.framebuffer = fb};
    pass.colors[0] = {LoadOp::clear, {1.0f, 1.0f, 1.0f, 1.0f}};
    cl.begin_render_pass(pass);
    cl.bind_pipeline(p);
    cl.push_uniforms(0, Vec4{v, v, v, v});
    cl.push_uniforms(1, Vec4{0.0f, 0.0f, 0.0f, 0.0f});
    cl.draw(3);
    cl.end_render_pass();
    must_submit(*dev, cl);
  };
  draw(0.5f);
  glEnablei(GL_BLEND, 0);  // what an overlay library might leave behind
  glBlendFunci(0, GL_ONE, GL_ONE);
  glUseProgram(0);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  dev->invalidate_state_cache();
  draw(0.25f);
  const auto px = as_vector<float>(dev->read_texture(tex, {.width = 1, .height = 1}));
  CHECK(px[0] == 0.25f);  // with blending still on it would be 1 + 0.25
  glDisablei(GL_BLEND, 0);
  dev->invalidate_state_cache();
}

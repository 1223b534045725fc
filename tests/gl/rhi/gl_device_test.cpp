// GL device: context checks, shader error reports with file:line, timer queries.
#include <string>

#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/timer_pool.hpp"
#include "brume/rhi/test/rhi_test_shaders.hpp"
#include "brume/test/gl_context.hpp"
#include "gl_rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

BRUME_RHI_ERROR_TEST(gl_context, "gl_context: create_gl_device refuses when no context is current", "[gl][rhi]") {
  brume::test::gl_context().release_current();
  auto r = create_gl_device();
  brume::test::gl_context().make_current();
  REQUIRE(!r.ok());
  CHECK(code_of(r) == ErrorCode::gl_context);
  INFO(r.error().message);
  CHECK(r.error().message.find("no OpenGL context is current") != std::string::npos);
}

TEST_CASE("Every code only the GL backend produces is produced by a test registered for it", "[gl][rhi]") {
  // The null suite covers the rest of the catalogue the same way (rhi_error_cases.hpp).
  for (ErrorCode c : all_error_codes()) {
    if (!produced_by_gl_only(c)) continue;
    INFO(to_string(c));
    const CoverageResult r = run_error_cases(c);
    CHECK(r.registered);
    CHECK(r.produced);
  }
}

TEST_CASE("The GL device reports GL 4.5 limits as capabilities", "[gl][rhi]") {
  auto dev = make_gl_device();
  const Capabilities& c = dev->capabilities();
  // GL 4.5 guarantees at least these (spec table 23.5x minimums).
  CHECK(c.max_color_targets == 8);
  CHECK(c.max_texture_size_3d >= 2048);
  CHECK(c.max_compute_invocations >= 1024);
  CHECK(c.max_uniform_block_size >= 16384);
  CHECK(c.max_image_bindings == 8);
  CHECK(dev->backend_name() == "gl");
}

BRUME_RHI_ERROR_TEST(shader_compile, "shader_compile: the error names the shader, the included file and line, and quotes the line",
          "[gl][rhi]") {
  // A resolved source as brume_add_shaders writes it: string 0 is the stage file, string 1 the
  // included lib.glsl, whose line 2 has the error.
  constexpr std::string_view src =
      "#version 450 core\n"
      "#line 2 0\n"
      "layout(local_size_x = 1) in;\n"
      "#line 1 1\n"
      "float lib_ok() { return 1.0; }\n"
      "float lib_bad() { return undefined_thing; }\n"
      "#line 4 0\n"
      "void main() {}\n";
  const std::string_view files[] = {"broken.comp", "lib.glsl"};
  auto dev = make_gl_device();
  auto r = dev->create_shader({.name = "broken", .compute = {src, files}});
  REQUIRE(!r.ok());
  CHECK(code_of(r) == ErrorCode::shader_compile);
  INFO(r.error().message);
  CHECK(r.error().message.find("shader broken: lib.glsl:2: ") != std::string::npos);
  CHECK(r.error().message.find("\n  > float lib_bad() { return undefined_thing; }") != std::string::npos);
}

TEST_CASE("format_shader_log maps Mesa and NVIDIA log lines through the file table", "[gl][rhi]") {
  constexpr std::string_view src = "#version 450 core\n#line 1 1\nint a;\nint b = c;\n#line 3 0\nvoid main() {}\n";
  const std::string_view files[] = {"main.frag", "inc.glsl"};
  // Mesa writes "<string>:<line>(<column>): ..."; string 1 line 2 is "int b = c;" in inc.glsl.
  CHECK(rhi::gl::format_shader_log("s", "fragment", src, files, "1:2(9): error: `c' undeclared\n") ==
        "shader s: inc.glsl:2: error: `c' undeclared\n  > int b = c;");
  // NVIDIA writes "<string>(<line>) : ..."; string 0 line 3 is "void main() {}" in main.frag.
  CHECK(rhi::gl::format_shader_log("s", "fragment", src, files, "0(3) : error C0000: syntax error") ==
        "shader s: main.frag:3: error C0000: syntax error\n  > void main() {}");
  // A string number outside the table and an unparsable line are still reported, not dropped.
  CHECK(rhi::gl::format_shader_log("s", "fragment", src, files, "7:1(1): error: x\nwarning without location") ==
        "shader s: <fragment source 7>:1: error: x\nshader s (fragment): warning without location");
}

BRUME_RHI_ERROR_TEST(shader_link, "shader_link: a vertex/fragment interface mismatch fails the link with the program's name", "[gl][rhi]") {
  auto dev = make_gl_device();
  constexpr std::string_view vs =
      "#version 450 core\nlayout(location = 0) out vec3 v;\nvoid main() { v = vec3(1.0); gl_Position = vec4(0.0); }\n";
  constexpr std::string_view fs =
      "#version 450 core\nlayout(location = 0) in vec4 v;\nout vec4 c;\nvoid main() { c = v; }\n";
  auto r = dev->create_shader({.name = "mismatch", .vertex = {vs, {}}, .fragment = {fs, {}}});
  REQUIRE(!r.ok());
  INFO(r.error().message);
  CHECK(code_of(r) == ErrorCode::shader_link);
  CHECK(r.error().message.find("shader mismatch: link failed") != std::string::npos);
}

BRUME_RHI_ERROR_TEST(shader_local_size, "shader_local_size: a ShaderDesc local size that contradicts the GLSL is rejected by GL", "[gl][rhi]") {
  auto dev = make_gl_device();
  auto r = dev->create_shader(
      {.name = "cs", .compute = {test_shaders::parity_comp, test_shaders::parity_comp_files}, .local_size = {32, 1, 1}});
  REQUIRE(!r.ok());
  CHECK(code_of(r) == ErrorCode::shader_local_size);
}

TEST_CASE("A timer around a render pass reports a positive GPU duration", "[gl][rhi]") {
  auto dev = make_gl_device();
  const TextureHandle tex = must(dev->create_texture(
      {.name = "t", .format = Format::rgba32f, .width = 128, .height = 128, .usage = TextureUsage::render_target}));
  FramebufferDesc fd{.name = "fb"};
  fd.colors[0] = {tex};
  const FramebufferHandle fb = must(dev->create_framebuffer(fd));
  const ShaderHandle sh = must(dev->create_shader({.name = "grad",
                                                   .vertex = {test_shaders::fullscreen_vert, test_shaders::fullscreen_vert_files},
                                                   .fragment = {test_shaders::gradient_frag, test_shaders::gradient_frag_files}}));
  const PipelineHandle p = must(dev->create_graphics_pipeline({.name = "grad", .shader = sh}));
  const TimerHandle t = must(dev->create_timer("pass"));
  CommandList cl("timed");
  cl.begin_timer(t);
  cl.begin_render_pass({.framebuffer = fb});
  cl.bind_pipeline(p);
  cl.push_uniforms(0, std::array<float, 4>{128.0f, 128.0f, 0.0f, 0.0f});
  cl.push_uniforms(1, std::array<float, 4>{0.0f, 0.0f, 0.0f, 0.0f});
  for (int i = 0; i < 8; ++i) cl.draw(3);
  cl.end_render_pass();
  cl.end_timer(t);
  must_submit(*dev, cl);
  dev->finish();
  auto r = dev->timer_result(t);
  REQUIRE(r.ok());
  REQUIRE(r->has_value());  // after finish() the queries are available
  CHECK(**r > 0u);
  CHECK(**r < 10'000'000'000ull);  // and below 10 s: a real duration, not garbage
}

TEST_CASE("TimerPool around a submit gives a positive GPU time in milliseconds", "[gl][rhi]") {
  auto dev = make_gl_device();
  const BufferHandle b = must(dev->create_buffer({.name = "b", .size = 1 << 16, .usage = BufferUsage::storage}));
  const ShaderHandle sh = must(dev->create_shader(
      {.name = "busy",
       .compute = {"#version 450 core\nlayout(local_size_x = 64) in;\n"
                   "layout(std430, binding = 0) buffer B { float v[]; };\n"
                   "void main() { uint i = gl_GlobalInvocationID.x; float x = float(i);\n"
                   "  for (int k = 0; k < 64; ++k) x = sin(x) + 1.0; v[i] = x; }\n",
                   {}}}));
  const PipelineHandle p = must(dev->create_compute_pipeline({.name = "busy", .shader = sh}));
  TimerPool pool(*dev);
  CommandList cl("busy");
  cl.bind_pipeline(p);
  cl.bind_storage_buffer(0, b);
  cl.dispatch((1 << 14) / 64);
  REQUIRE(pool.begin(1, 0).ok());
  must_submit(*dev, cl);
  REQUIRE(pool.end(1, 0).ok());
  dev->finish();
  std::vector<double> ms(1, -1.0);
  auto r = pool.read(1, ms);
  REQUIRE(r.ok());
  REQUIRE(*r);
  INFO("GPU ms " << ms[0]);
  CHECK(ms[0] > 0.0);
  CHECK(ms[0] < 10'000.0);
}

// One test per RHI validation error code: the null device must reject exactly that misuse with exactly that code.
//
// The fact checked: validation sits above the backend and maps each misuse to its catalogue entry,
// and a rejected call or list changes nothing. Backend-only codes (shader_compile, shader_link,
// gl_context) are produced by the GL suite; gl_backend (driver failure on validated input) cannot
// be provoked on purpose (rhi_error_cases.hpp lists both). missing_barrier: barrier_test.cpp.
#include <algorithm>
#include <limits>

#include "brume/rhi/null/null_device.hpp"
#include "rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

constexpr std::string_view kCompute = "#version 450 core\nlayout(local_size_x = 64) in;\nvoid main() {}\n";
constexpr std::string_view kVertex = "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";
constexpr std::string_view kFragment = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";

void noop_kernel(const KernelContext&, std::uint32_t, std::uint32_t) {}

struct Fixture {
  std::unique_ptr<NullDevice> dev;
  BufferHandle storage, uniform, vertex, index;
  TextureHandle color, color_small, depth, sampled, storage_image, integer_tex;
  SamplerHandle linear, nearest;
  ShaderHandle cs, gfx;
  PipelineHandle cpipe, gpipe, gpipe_vb;
  FramebufferHandle fb;
  TimerHandle timer;

  explicit Fixture(const Capabilities& caps = {}) : dev(create_null_device({.capabilities = caps})) {
    storage = *dev->create_buffer({.name = "storage", .size = 1024, .usage = BufferUsage::storage});
    uniform = *dev->create_buffer({.name = "uniform", .size = 1024, .usage = BufferUsage::uniform});
    vertex = *dev->create_buffer({.name = "vertex", .size = 1024, .usage = BufferUsage::vertex});
    index = *dev->create_buffer({.name = "index", .size = 1024, .usage = BufferUsage::index});
    color = *dev->create_texture({.name = "color", .width = 16, .height = 16,
                                  .usage = TextureUsage::render_target | TextureUsage::sampled});
    color_small = *dev->create_texture({.name = "color_small", .width = 8, .height = 8,
                                        .usage = TextureUsage::render_target});
    depth = *dev->create_texture({.name = "depth", .format = Format::depth32f, .width = 16, .height = 16,
                                  .usage = TextureUsage::render_target});
    sampled = *dev->create_texture({.name = "sampled", .width = 16, .height = 16, .mip_levels = 2});
    storage_image = *dev->create_texture({.name = "img", .format = Format::rgba32f, .width = 8, .height = 8,
                                          .usage = TextureUsage::storage});
    integer_tex = *dev->create_texture({.name = "int", .format = Format::r32ui, .width = 8, .height = 8});
    linear = *dev->create_sampler({.name = "linear"});
    nearest = *dev->create_sampler({.name = "nearest", .min_filter = Filter::nearest, .mag_filter = Filter::nearest});
    if (caps.compute) {
      cs = *dev->create_shader({.name = "cs", .compute = {kCompute, {}}, .cpu_kernel = noop_kernel});
      cpipe = *dev->create_compute_pipeline({.name = "cpipe", .shader = cs});
    }
    gfx = *dev->create_shader({.name = "gfx", .vertex = {kVertex, {}}, .fragment = {kFragment, {}}});
    gpipe = *dev->create_graphics_pipeline({.name = "gpipe", .shader = gfx});
    GraphicsPipelineDesc vb{.name = "gpipe_vb", .shader = gfx};
    vb.vertex_layout.attributes[0] = {VertexFormat::float3, 0, 0};
    vb.vertex_layout.buffers[0] = {12, false};
    gpipe_vb = *dev->create_graphics_pipeline(vb);
    FramebufferDesc fd{.name = "fb"};
    fd.colors[0] = {color};
    fd.depth = {depth};
    fb = *dev->create_framebuffer(fd);
    if (caps.timer_queries) timer = *dev->create_timer("t");
  }

  ErrorCode submit(const CommandList& cl) { return code_of(dev->submit(cl)); }
  RenderPassDesc pass() const { return {.framebuffer = fb}; }
};

}  // namespace

TEST_CASE("The catalogue lists every code once, with a name and a description", "[null][rhi]") {
  // Codes are stable numbers; a duplicate would make two failures indistinguishable.
  auto codes = std::vector<ErrorCode>(all_error_codes().begin(), all_error_codes().end());
  std::sort(codes.begin(), codes.end());
  CHECK(std::adjacent_find(codes.begin(), codes.end()) == codes.end());
  for (ErrorCode c : codes) {
    CHECK(to_string(c) != "unknown");
    CHECK(!description(c).empty());
    CHECK(static_cast<int>(c) > 3000);
    CHECK(static_cast<int>(c) < 3100);
  }
  CHECK(to_string(static_cast<ErrorCode>(1)) == "unknown");
}

TEST_CASE("Every catalogue code is produced by a test registered for it", "[null][rhi]") {
  // The codes come from the X-macro; what counts as tested is what a registered body made the
  // device return (observed by code_of). GL-only codes are checked the same way by the GL suite.
  for (ErrorCode c : all_error_codes()) {
    if (produced_by_gl_only(c) || unprovokable(c)) continue;
    INFO(to_string(c));
    const CoverageResult r = run_error_cases(c);
    CHECK(r.registered);
    CHECK(r.produced);
  }
}

TEST_CASE("The coverage check fails for a code no registered test produces", "[null][rhi]") {
  // Registered cases exist only for catalogue codes; a value outside the catalogue has none.
  const CoverageResult r = run_error_cases(static_cast<ErrorCode>(3099));
  CHECK(!r.registered);
  CHECK(!r.produced);
}

BRUME_RHI_ERROR_TEST(stale_handle, "stale_handle: a destroyed buffer's handle is rejected, the slot's new occupant is not reachable by it",
          "[null][rhi]") {
  Fixture f;
  const BufferHandle old = *f.dev->create_buffer({.name = "a", .size = 16, .usage = BufferUsage::storage});
  REQUIRE(f.dev->destroy(old).ok());
  const BufferHandle reused = *f.dev->create_buffer({.name = "b", .size = 32, .usage = BufferUsage::storage});
  CHECK(reused.index == old.index);  // the slot is reused, the generation differs
  CHECK(code_of(f.dev->destroy(old)) == ErrorCode::stale_handle);
  CHECK(code_of(f.dev->read_buffer(old)) == ErrorCode::stale_handle);
  CommandList cl("stale");
  cl.bind_storage_buffer(0, old);
  CHECK(f.submit(cl) == ErrorCode::stale_handle);
  CHECK(code_of(f.dev->create_compute_pipeline({.shader = ShaderHandle{}})) == ErrorCode::stale_handle);
  CHECK(f.dev->buffer_info(reused)->size == 32);
}

BRUME_RHI_ERROR_TEST(unsupported, "unsupported: capabilities switched off reject compute, geometry, depth clamp, timers and windows",
          "[null][rhi]") {
  Fixture f(Capabilities{.compute = false, .geometry_shaders = false, .timer_queries = false, .depth_clamp = false,
                         .polygon_mode_line = false});
  CHECK(code_of(f.dev->create_shader({.name = "c", .compute = {kCompute, {}}})) == ErrorCode::unsupported);
  CHECK(code_of(f.dev->create_shader(
            {.name = "g", .vertex = {kVertex, {}}, .geometry = {kVertex, {}}})) == ErrorCode::unsupported);
  CHECK(code_of(f.dev->create_graphics_pipeline({.shader = f.gfx, .depth = {.clamp = true}})) ==
        ErrorCode::unsupported);
  CHECK(code_of(f.dev->create_graphics_pipeline({.shader = f.gfx, .raster = {.polygon = PolygonMode::line}})) ==
        ErrorCode::unsupported);
  CHECK(code_of(f.dev->create_timer("t")) == ErrorCode::unsupported);
  CommandList cl("default fb");
  cl.begin_render_pass({});
  cl.end_render_pass();
  CHECK(f.submit(cl) == ErrorCode::unsupported);
}

BRUME_RHI_ERROR_TEST(buffer_size_zero, "buffer_size_zero", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_buffer({.name = "z", .usage = BufferUsage::storage})) == ErrorCode::buffer_size_zero);
}

BRUME_RHI_ERROR_TEST(buffer_usage_none, "buffer_usage_none", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_buffer({.name = "u", .size = 4})) == ErrorCode::buffer_usage_none);
}

BRUME_RHI_ERROR_TEST(buffer_initial_data_size, "buffer_initial_data_size", "[null][rhi]") {
  Fixture f;
  const std::vector<std::byte> three(3);
  CHECK(code_of(f.dev->create_buffer({.name = "d", .size = 4, .usage = BufferUsage::vertex, .initial_data = three})) ==
        ErrorCode::buffer_initial_data_size);
}

BRUME_RHI_ERROR_TEST(buffer_range, "buffer_range: updates, reads, binds and copies past the end, misaligned uniform offsets", "[null][rhi]") {
  Fixture f;
  const std::vector<std::byte> eight(8);
  CHECK(code_of(f.dev->update_buffer(f.storage, 1020, eight)) == ErrorCode::buffer_range);
  CHECK(code_of(f.dev->read_buffer(f.storage, 1000, 100)) == ErrorCode::buffer_range);
  CommandList a("bind");
  a.bind_storage_buffer(0, f.storage, 512, 1024);
  CHECK(f.submit(a) == ErrorCode::buffer_range);
  CommandList b("align");
  b.bind_uniform_buffer(0, f.uniform, 4, 16);  // default alignment 256
  CHECK(f.submit(b) == ErrorCode::buffer_range);
  CommandList c("copy overlap");
  c.copy_buffer(f.storage, 0, f.storage, 8, 16);
  CHECK(f.submit(c) == ErrorCode::buffer_range);
  CommandList d("cmd update");
  d.update_buffer(f.storage, 1023, eight);
  CHECK(f.submit(d) == ErrorCode::buffer_range);
}

BRUME_RHI_ERROR_TEST(texture_extent_zero, "texture_extent_zero", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_texture({.name = "t", .width = 4})) == ErrorCode::texture_extent_zero);
}

BRUME_RHI_ERROR_TEST(texture_format_none, "texture_format_none", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_texture({.name = "t", .format = Format::undefined, .width = 4, .height = 4})) ==
        ErrorCode::texture_format_none);
}

BRUME_RHI_ERROR_TEST(texture_too_large, "texture_too_large", "[null][rhi]") {
  Fixture f(Capabilities{.max_texture_size_3d = 64});
  CHECK(code_of(f.dev->create_texture({.name = "t", .type = TextureType::tex3d, .width = 8, .height = 8,
                                       .depth_or_layers = 65})) == ErrorCode::texture_too_large);
  CHECK(code_of(f.dev->create_texture({.name = "t", .width = 16385, .height = 1})) == ErrorCode::texture_too_large);
}

BRUME_RHI_ERROR_TEST(texture_mip_levels, "texture_mip_levels: 0 or more levels than the full chain", "[null][rhi]") {
  Fixture f;
  // A 16x4 texture has levels 16, 8, 4, 2, 1: five, so six is one too many.
  CHECK(code_of(f.dev->create_texture({.name = "t", .width = 16, .height = 4, .mip_levels = 6})) ==
        ErrorCode::texture_mip_levels);
  CHECK(code_of(f.dev->create_texture({.name = "t", .width = 16, .height = 4, .mip_levels = 0})) ==
        ErrorCode::texture_mip_levels);
  CHECK(f.dev->create_texture({.name = "t", .width = 16, .height = 4, .mip_levels = 5}).ok());
}

BRUME_RHI_ERROR_TEST(texture_cube_shape, "texture_cube_shape", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_texture({.name = "c", .type = TextureType::cube, .width = 8, .height = 4,
                                       .depth_or_layers = 6})) == ErrorCode::texture_cube_shape);
  CHECK(code_of(f.dev->create_texture({.name = "c", .type = TextureType::cube, .width = 8, .height = 8})) ==
        ErrorCode::texture_cube_shape);
}

BRUME_RHI_ERROR_TEST(texture_depth_format_usage, "texture_depth_format_usage", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_texture({.name = "d", .type = TextureType::tex3d, .format = Format::depth24, .width = 4,
                                       .height = 4, .depth_or_layers = 4})) == ErrorCode::texture_depth_format_usage);
  CHECK(code_of(f.dev->create_texture({.name = "d", .format = Format::depth32f, .width = 4, .height = 4,
                                       .usage = TextureUsage::storage})) == ErrorCode::texture_depth_format_usage);
}

BRUME_RHI_ERROR_TEST(texture_region, "texture_region: outside the mip level or a missing mip", "[null][rhi]") {
  Fixture f;
  // mip 1 of a 16x16 texture is 8x8.
  CHECK(code_of(f.dev->read_texture(f.sampled, {.mip = 1, .x = 4, .width = 5})) == ErrorCode::texture_region);
  CHECK(code_of(f.dev->read_texture(f.sampled, {.mip = 2})) == ErrorCode::texture_region);
  CommandList cl("image mip");
  cl.bind_image(0, f.storage_image, 1);
  CHECK(f.submit(cl) == ErrorCode::texture_region);
}

BRUME_RHI_ERROR_TEST(data_size, "data_size", "[null][rhi]") {
  Fixture f;
  const std::vector<std::byte> wrong(16 * 16 * 4 - 1);
  CHECK(code_of(f.dev->update_texture(f.sampled, {}, wrong)) == ErrorCode::data_size);
}

BRUME_RHI_ERROR_TEST(texture_layers, "texture_layers", "[null][rhi]") {
  Fixture f(Capabilities{.max_array_layers = 8});
  CHECK(code_of(f.dev->create_texture({.name = "t", .width = 4, .height = 4, .depth_or_layers = 2})) ==
        ErrorCode::texture_layers);
  CHECK(code_of(f.dev->create_texture({.name = "a", .type = TextureType::tex2d_array, .width = 4, .height = 4,
                                       .depth_or_layers = 9})) == ErrorCode::texture_layers);
}

BRUME_RHI_ERROR_TEST(texture_usage_none, "texture_usage_none", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_texture({.name = "t", .width = 4, .height = 4, .usage = TextureUsage::none})) ==
        ErrorCode::texture_usage_none);
}

BRUME_RHI_ERROR_TEST(sampler_lod_range, "sampler_lod_range", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_sampler({.min_lod = 2.0f, .max_lod = 1.0f})) == ErrorCode::sampler_lod_range);
  CHECK(code_of(f.dev->create_sampler({.max_lod = std::numeric_limits<float>::quiet_NaN()})) ==
        ErrorCode::sampler_lod_range);
}

BRUME_RHI_ERROR_TEST(sampler_anisotropy, "sampler_anisotropy", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_sampler({.max_anisotropy = 0.5f})) == ErrorCode::sampler_anisotropy);
  CHECK(code_of(f.dev->create_sampler({.max_anisotropy = 17.0f})) == ErrorCode::sampler_anisotropy);
}

BRUME_RHI_ERROR_TEST(shader_no_stage, "shader_no_stage", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_shader({.name = "s"})) == ErrorCode::shader_no_stage);
  CHECK(code_of(f.dev->create_shader({.name = "s", .fragment = {kFragment, {}}})) == ErrorCode::shader_no_stage);
}

BRUME_RHI_ERROR_TEST(shader_mixed_stages, "shader_mixed_stages", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_shader({.name = "s", .vertex = {kVertex, {}}, .compute = {kCompute, {}}})) ==
        ErrorCode::shader_mixed_stages);
}

BRUME_RHI_ERROR_TEST(shader_kernel_without_compute, "shader_kernel_without_compute", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_shader({.name = "s", .vertex = {kVertex, {}}, .cpu_kernel = noop_kernel})) ==
        ErrorCode::shader_kernel_without_compute);
}

BRUME_RHI_ERROR_TEST(shader_local_size, "shader_local_size: not a literal, zero, or above the device limit", "[null][rhi]") {
  Fixture f;
  constexpr std::string_view kNamed = "#version 450 core\nlayout(local_size_x = kGroup) in;\nvoid main() {}\n";
  CHECK(code_of(f.dev->create_shader({.name = "s", .compute = {kNamed, {}}})) == ErrorCode::shader_local_size);
  CHECK(code_of(f.dev->create_shader({.name = "s", .compute = {kCompute, {}}, .local_size = {0, 1, 1}})) ==
        ErrorCode::shader_local_size);
  CHECK(code_of(f.dev->create_shader({.name = "s", .compute = {kCompute, {}}, .local_size = {64, 32, 1}})) ==
        ErrorCode::shader_local_size);
  // The same source with the size given explicitly is accepted, and a literal layout is parsed.
  CHECK(f.dev->create_shader({.name = "s", .compute = {kNamed, {}}, .local_size = {8, 8, 1}}).ok());
  constexpr std::string_view k3 =
      "#version 450 core\n// local_size_x in a comment\nlayout(local_size_x = 4, local_size_z = 2, local_size_y=3) in;\n";
  auto s = f.dev->create_shader({.name = "s3", .compute = {k3, {}}});
  REQUIRE(s.ok());
  CHECK(f.dev->shader_info(*s)->local_size == Uint3{4, 3, 2});
}

BRUME_RHI_ERROR_TEST(shader_no_kernel, "shader_no_kernel: the null device cannot run a compute shader without a CPU kernel", "[null][rhi]") {
  Fixture f;
  const ShaderHandle s = *f.dev->create_shader({.name = "gpu-only", .compute = {kCompute, {}}});
  const PipelineHandle p = *f.dev->create_compute_pipeline({.name = "gpu-only", .shader = s});
  CommandList cl("no kernel");
  cl.bind_pipeline(p);
  cl.dispatch(1);
  CHECK(f.submit(cl) == ErrorCode::shader_no_kernel);
}

BRUME_RHI_ERROR_TEST(pipeline_shader_kind, "pipeline_shader_kind", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_graphics_pipeline({.shader = f.cs})) == ErrorCode::pipeline_shader_kind);
  CHECK(code_of(f.dev->create_compute_pipeline({.shader = f.gfx})) == ErrorCode::pipeline_shader_kind);
}

BRUME_RHI_ERROR_TEST(pipeline_vertex_layout, "pipeline_vertex_layout: attribute past its stride or on a slot without stride", "[null][rhi]") {
  Fixture f;
  GraphicsPipelineDesc d{.name = "p", .shader = f.gfx};
  d.vertex_layout.attributes[1] = {VertexFormat::float4, 0, 4};
  d.vertex_layout.buffers[0].stride = 16;  // 4 + 16 > 16
  CHECK(code_of(f.dev->create_graphics_pipeline(d)) == ErrorCode::pipeline_vertex_layout);
  d.vertex_layout.attributes[1] = {VertexFormat::float1, 3, 0};  // slot 3 has stride 0
  CHECK(code_of(f.dev->create_graphics_pipeline(d)) == ErrorCode::pipeline_vertex_layout);
  d.vertex_layout.attributes[1] = {VertexFormat::float1, kMaxVertexBuffers, 0};
  CHECK(code_of(f.dev->create_graphics_pipeline(d)) == ErrorCode::pipeline_vertex_layout);
}

BRUME_RHI_ERROR_TEST(pipeline_color_targets, "pipeline_color_targets", "[null][rhi]") {
  Fixture f(Capabilities{.max_color_targets = 4});
  CHECK(code_of(f.dev->create_graphics_pipeline({.shader = f.gfx, .color_targets = 5})) ==
        ErrorCode::pipeline_color_targets);
}

BRUME_RHI_ERROR_TEST(framebuffer_empty, "framebuffer_empty", "[null][rhi]") {
  Fixture f;
  CHECK(code_of(f.dev->create_framebuffer({.name = "e"})) == ErrorCode::framebuffer_empty);
}

BRUME_RHI_ERROR_TEST(framebuffer_attachment, "framebuffer_attachment: usage, aspect, mip and layer", "[null][rhi]") {
  Fixture f;
  FramebufferDesc d{.name = "f"};
  d.colors[0] = {f.sampled};  // no render_target usage
  CHECK(code_of(f.dev->create_framebuffer(d)) == ErrorCode::framebuffer_attachment);
  d.colors[0] = {f.depth};  // depth format as colour
  CHECK(code_of(f.dev->create_framebuffer(d)) == ErrorCode::framebuffer_attachment);
  d.colors[0] = {f.color, 1};  // mip 1 of a 1-level texture
  CHECK(code_of(f.dev->create_framebuffer(d)) == ErrorCode::framebuffer_attachment);
  d.colors[0] = {f.color, 0, 1};  // layer 1 of a 2-D texture
  CHECK(code_of(f.dev->create_framebuffer(d)) == ErrorCode::framebuffer_attachment);
  d.colors[0] = {f.color};
  d.depth = {f.color};  // colour format as depth
  CHECK(code_of(f.dev->create_framebuffer(d)) == ErrorCode::framebuffer_attachment);
}

BRUME_RHI_ERROR_TEST(framebuffer_size_mismatch, "framebuffer_size_mismatch", "[null][rhi]") {
  Fixture f;
  FramebufferDesc d{.name = "f"};
  d.colors[0] = {f.color};
  d.colors[1] = {f.color_small};
  CHECK(code_of(f.dev->create_framebuffer(d)) == ErrorCode::framebuffer_size_mismatch);
}

BRUME_RHI_ERROR_TEST(framebuffer_color_gap, "framebuffer_color_gap", "[null][rhi]") {
  Fixture f(Capabilities{.max_color_targets = 2});
  FramebufferDesc d{.name = "f"};
  d.colors[1] = {f.color};  // colors[0] empty
  CHECK(code_of(f.dev->create_framebuffer(d)) == ErrorCode::framebuffer_color_gap);
  const TextureHandle c2 = *f.dev->create_texture({.width = 16, .height = 16, .usage = TextureUsage::render_target});
  const TextureHandle c3 = *f.dev->create_texture({.width = 16, .height = 16, .usage = TextureUsage::render_target});
  FramebufferDesc three{.name = "three"};
  three.colors[0] = {f.color};
  three.colors[1] = {c2};
  three.colors[2] = {c3};  // the device allows 2
  CHECK(code_of(f.dev->create_framebuffer(three)) == ErrorCode::framebuffer_color_gap);
}

BRUME_RHI_ERROR_TEST(cmd_pass_state, "cmd_pass_state: nested begin, end without begin, pass left open", "[null][rhi]") {
  Fixture f;
  CommandList nested("nested");
  nested.begin_render_pass(f.pass());
  nested.begin_render_pass(f.pass());
  CHECK(f.submit(nested) == ErrorCode::cmd_pass_state);
  CommandList end("end");
  end.end_render_pass();
  CHECK(f.submit(end) == ErrorCode::cmd_pass_state);
  CommandList open("open");
  open.begin_render_pass(f.pass());
  CHECK(f.submit(open) == ErrorCode::cmd_pass_state);
}

BRUME_RHI_ERROR_TEST(cmd_outside_pass, "cmd_outside_pass", "[null][rhi]") {
  Fixture f;
  CommandList cl("outside");
  cl.bind_pipeline(f.gpipe);
  cl.draw(3);
  CHECK(f.submit(cl) == ErrorCode::cmd_outside_pass);
  CommandList vp("viewport");
  vp.set_viewport({0, 0, 4, 4});
  CHECK(f.submit(vp) == ErrorCode::cmd_outside_pass);
}

BRUME_RHI_ERROR_TEST(cmd_inside_pass, "cmd_inside_pass", "[null][rhi]") {
  Fixture f;
  CommandList cl("inside");
  cl.begin_render_pass(f.pass());
  cl.bind_pipeline(f.cpipe);
  cl.dispatch(1);
  cl.end_render_pass();
  CHECK(f.submit(cl) == ErrorCode::cmd_inside_pass);
}

BRUME_RHI_ERROR_TEST(cmd_no_pipeline, "cmd_no_pipeline: no pipeline, or one of the other kind", "[null][rhi]") {
  Fixture f;
  CommandList a("none");
  a.dispatch(1);
  CHECK(f.submit(a) == ErrorCode::cmd_no_pipeline);
  CommandList b("graphics for dispatch");
  b.bind_pipeline(f.gpipe);
  b.dispatch(1);
  CHECK(f.submit(b) == ErrorCode::cmd_no_pipeline);
  CommandList c("compute for draw");
  c.begin_render_pass(f.pass());
  c.bind_pipeline(f.cpipe);
  c.draw(3);
  c.end_render_pass();
  CHECK(f.submit(c) == ErrorCode::cmd_no_pipeline);
}

BRUME_RHI_ERROR_TEST(cmd_binding_slot, "cmd_binding_slot", "[null][rhi]") {
  Fixture f;
  CommandList a("storage");
  a.bind_storage_buffer(16, f.storage);
  CHECK(f.submit(a) == ErrorCode::cmd_binding_slot);
  CommandList b("image");
  b.bind_image(8, f.storage_image);
  CHECK(f.submit(b) == ErrorCode::cmd_binding_slot);
  CommandList c("vertex");
  c.bind_vertex_buffer(kMaxVertexBuffers, f.vertex);
  CHECK(f.submit(c) == ErrorCode::cmd_binding_slot);
}

BRUME_RHI_ERROR_TEST(cmd_buffer_usage, "cmd_buffer_usage", "[null][rhi]") {
  Fixture f;
  CommandList a("uniform as storage");
  a.bind_storage_buffer(0, f.uniform);
  CHECK(f.submit(a) == ErrorCode::cmd_buffer_usage);
  CommandList b("storage as index");
  b.bind_index_buffer(f.storage, IndexType::uint32);
  CHECK(f.submit(b) == ErrorCode::cmd_buffer_usage);
}

BRUME_RHI_ERROR_TEST(cmd_texture_usage, "cmd_texture_usage: usage flags, integer texture with linear filter, comparison on colour", "[null][rhi]") {
  Fixture f;
  CommandList a("image without storage");
  a.bind_image(0, f.sampled);
  CHECK(f.submit(a) == ErrorCode::cmd_texture_usage);
  CommandList b("sampling a storage-only image");
  b.bind_texture(0, f.storage_image, f.linear);
  CHECK(f.submit(b) == ErrorCode::cmd_texture_usage);
  CommandList c("linear on r32ui");
  c.bind_texture(0, f.integer_tex, f.linear);
  CHECK(f.submit(c) == ErrorCode::cmd_texture_usage);
  CommandList ok("nearest on r32ui");
  ok.bind_texture(0, f.integer_tex, f.nearest);
  CHECK(f.dev->submit(ok).ok());
  const SamplerHandle shadow = *f.dev->create_sampler({.compare = true});
  CommandList d("compare on colour");
  d.bind_texture(0, f.sampled, shadow);
  CHECK(f.submit(d) == ErrorCode::cmd_texture_usage);
}

BRUME_RHI_ERROR_TEST(cmd_missing_binding, "cmd_missing_binding: vertex buffer the layout reads, index buffer of an indexed draw", "[null][rhi]") {
  Fixture f;
  CommandList a("no vb");
  a.begin_render_pass(f.pass());
  a.bind_pipeline(f.gpipe_vb);
  a.draw(3);
  a.end_render_pass();
  CHECK(f.submit(a) == ErrorCode::cmd_missing_binding);
  CommandList b("no ib");
  b.begin_render_pass(f.pass());
  b.bind_pipeline(f.gpipe);
  b.draw_indexed(3);
  b.end_render_pass();
  CHECK(f.submit(b) == ErrorCode::cmd_missing_binding);
}

BRUME_RHI_ERROR_TEST(cmd_dispatch_size, "cmd_dispatch_size", "[null][rhi]") {
  Fixture f;
  CommandList a("zero");
  a.bind_pipeline(f.cpipe);
  a.dispatch(0);
  CHECK(f.submit(a) == ErrorCode::cmd_dispatch_size);
  CommandList b("too many");
  b.bind_pipeline(f.cpipe);
  b.dispatch(65536);
  CHECK(f.submit(b) == ErrorCode::cmd_dispatch_size);
  CommandList c("over 2^32 invocations");
  c.bind_pipeline(f.cpipe);
  c.dispatch(65535, 65535, 1);  // 64 * 65535^2 > 2^32
  CHECK(f.submit(c) == ErrorCode::cmd_dispatch_size);
}

BRUME_RHI_ERROR_TEST(cmd_debug_group, "cmd_debug_group", "[null][rhi]") {
  Fixture f;
  CommandList a("pop");
  a.pop_debug_group();
  CHECK(f.submit(a) == ErrorCode::cmd_debug_group);
  CommandList b("open");
  b.push_debug_group("g");
  CHECK(f.submit(b) == ErrorCode::cmd_debug_group);
}

BRUME_RHI_ERROR_TEST(cmd_timer_state, "cmd_timer_state", "[null][rhi]") {
  Fixture f;
  CommandList a("end");
  a.end_timer(f.timer);
  CHECK(f.submit(a) == ErrorCode::cmd_timer_state);
  CommandList b("twice");
  b.begin_timer(f.timer);
  b.begin_timer(f.timer);
  CHECK(f.submit(b) == ErrorCode::cmd_timer_state);
  CommandList c("open");
  c.begin_timer(f.timer);
  CHECK(f.submit(c) == ErrorCode::cmd_timer_state);
  CHECK(code_of(f.dev->timer_result(f.timer)) == ErrorCode::cmd_timer_state);  // never completed
  // Device-level marks: begin twice, end without begin, and a list beginning a running timer.
  CHECK(code_of(f.dev->end_timer(f.timer)) == ErrorCode::cmd_timer_state);
  REQUIRE(f.dev->begin_timer(f.timer).ok());
  CHECK(code_of(f.dev->begin_timer(f.timer)) == ErrorCode::cmd_timer_state);
  CommandList d("running");
  d.begin_timer(f.timer);
  d.end_timer(f.timer);
  CHECK(f.submit(d) == ErrorCode::cmd_timer_state);
  REQUIRE(f.dev->end_timer(f.timer).ok());
  CHECK(f.submit(d) == ErrorCode{0});
}

BRUME_RHI_ERROR_TEST(cmd_barrier_empty, "cmd_barrier_empty", "[null][rhi]") {
  Fixture f;
  CommandList cl("barrier");
  cl.barrier(BarrierFlags::none);
  CHECK(f.submit(cl) == ErrorCode::cmd_barrier_empty);
}

BRUME_RHI_ERROR_TEST(cmd_uniform_size, "cmd_uniform_size", "[null][rhi]") {
  Fixture f(Capabilities{.max_uniform_block_size = 256});
  CommandList a("empty push");
  a.push_uniforms(0, std::span<const std::byte>{});
  CHECK(f.submit(a) == ErrorCode::cmd_uniform_size);
  CommandList b("bound too big");
  b.bind_uniform_buffer(0, f.uniform, 0, 512);
  CHECK(f.submit(b) == ErrorCode::cmd_uniform_size);
}

BRUME_RHI_ERROR_TEST(cmd_copy_mismatch, "cmd_copy_mismatch: formats differ or the copy does not fit", "[null][rhi]") {
  Fixture f;
  CommandList a("formats");
  a.copy_texture(f.sampled, {}, f.storage_image);
  CHECK(f.submit(a) == ErrorCode::cmd_copy_mismatch);
  CommandList b("fit");
  b.copy_texture(f.color, {}, f.color_small);  // 16x16 into 8x8
  CHECK(f.submit(b) == ErrorCode::cmd_copy_mismatch);
}

BRUME_RHI_ERROR_TEST(cmd_framebuffer_mismatch, "cmd_framebuffer_mismatch: too many pipeline targets, sampling an attachment", "[null][rhi]") {
  Fixture f;
  const PipelineHandle two = *f.dev->create_graphics_pipeline({.shader = f.gfx, .color_targets = 2});
  CommandList a("targets");
  a.begin_render_pass(f.pass());
  a.bind_pipeline(two);
  a.draw(3);
  a.end_render_pass();
  CHECK(f.submit(a) == ErrorCode::cmd_framebuffer_mismatch);
  CommandList b("feedback");
  b.begin_render_pass(f.pass());
  b.bind_pipeline(f.gpipe);
  b.bind_texture(0, f.color, f.linear);
  b.draw(3);
  b.end_render_pass();
  CHECK(f.submit(b) == ErrorCode::cmd_framebuffer_mismatch);
}

TEST_CASE("A rejected list executes nothing, and the error names the list, index and command", "[null][rhi]") {
  Fixture f;
  const std::vector<std::uint32_t> ones(4, 1u);
  CommandList cl("half-bad");
  cl.update_buffer(f.storage, 0, rhi::test::bytes_of(ones));
  cl.barrier(BarrierFlags::none);
  f.dev->clear_trace();
  Status s = f.dev->submit(cl);
  REQUIRE(!s.ok());
  CHECK(s.error().message.find("half-bad[1] barrier") != std::string::npos);
  CHECK(s.error().message.find("[rhi.cmd_barrier_empty]") != std::string::npos);
  const auto data = rhi::test::as_vector<std::uint32_t>(*f.dev->read_buffer(f.storage, 0, 16));
  CHECK(data == std::vector<std::uint32_t>(4, 0u));  // the update before the bad command did not run
  CHECK(f.dev->trace().find("submit") == std::string_view::npos);
}

TEST_CASE("A desc error names the desc, its name, the field and the value", "[null][rhi]") {
  Fixture f;
  auto r = f.dev->create_texture({.name = "shadow-map", .width = 16, .height = 4, .mip_levels = 9});
  REQUIRE(!r.ok());
  CHECK(r.error().message == "TextureDesc 'shadow-map': mip_levels 9 (the full chain has 5) [rhi.texture_mip_levels]");
}

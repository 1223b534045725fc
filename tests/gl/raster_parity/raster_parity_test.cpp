// Raster parity: the same draws, and the same core Renderer frame, on llvmpipe and on the null device, pixel by pixel.
//
// Tolerances, and why:
//  * Coverage. Both snap vertices to 1/256 pixel and use a top-left rule, but they clip and
//    compute window positions in different float order, so a pixel centre within about 1/256 px
//    of an edge can go to the other side. Such a pixel shows an unrelated colour (another
//    triangle or the background). These are counted: at most 8 per 160x90 image (measured: 0..3),
//    and every one must lie next to an edge (its 3x3 neighbourhood in the GL image not uniform).
//  * Values where both chose the same triangle. Both interpolate from the unsnapped float
//    positions, perspective-correct; they differ only in the order of float operations (GL's
//    plane equations relative to a vertex vs the null device's double-precision weights), a few
//    1e-6 per varying (measured max 1.0e-5 for one layer, 1.6e-5 for additive sums of a few
//    layers): bound 5e-5 absolute. Window depth: measured max 3.8e-6, bound 1e-5.
//  * The core frame (RGBA8 after tone mapping): the lighting and tone-map arithmetic is the same
//    float formula on both sides, but GL's pow/inversesqrt are not correctly rounded, and the unorm
//    conversion may round either way at a half step: at most 1/255 per channel (measured: 263 of
//    14400 pixels differ by exactly 1/255, none by more). Pixels next to an edge may differ more
//    (coverage, see above), at most 0.5% of the image.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/pavilion.hpp"

using namespace brume;
using namespace brume::rhi;

namespace {

constexpr std::uint32_t kW = 160, kH = 90;

constexpr std::string_view kVertexGlsl =
    "#version 450 core\n"
    "layout(location = 0) in vec4 a_position;\n"
    "layout(location = 1) in vec4 a_color;\n"
    "layout(location = 0) out vec4 v_color;\n"
    "void main() {\n"
    "  v_color = a_color;\n"
    "  gl_Position = a_position;\n"
    "}\n";
constexpr std::string_view kFragmentGlsl =
    "#version 450 core\n"
    "layout(location = 0) in vec4 v_color;\n"
    "layout(location = 0) out vec4 o_color;\n"
    "void main() { o_color = v_color; }\n";

struct Vertex {
  std::array<float, 4> position;  // clip space
  std::array<float, 4> color;
};

// Random triangles in perspective (clip w in [0.5, 3]), some crossing the near plane and the
// viewport's borders, in random depth order.
std::vector<Vertex> random_scene(std::uint32_t seed, std::uint32_t triangles, float reach = 1.3f, float z_min = -1.2f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> xy(-reach, reach), z(z_min, 1.0f), w(0.5f, 3.0f), c(0.0f, 1.0f);
  std::vector<Vertex> v;
  for (std::uint32_t t = 0; t < triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      const float cw = w(rng);
      v.push_back({{xy(rng) * cw, xy(rng) * cw, z(rng) * cw, cw}, {c(rng), c(rng), c(rng), 1.0f}});
    }
  return v;
}

struct Images {
  std::vector<float> color;  // rgba32f
  std::vector<float> depth;
};

Images draw_on(Device& dev, const std::vector<Vertex>& vertices, const GraphicsPipelineDesc& state) {
  const auto must = [](auto r) {
    if (!r.ok()) FAIL(r.error().message);
    return std::move(r).value();
  };
  ShaderDesc sd{.name = "parity", .vertex = {kVertexGlsl, {}}, .fragment = {kFragmentGlsl, {}}};
  sd.cpu_raster = {.vertex =
                       [](const KernelBindings&, const VertexInput& in, VertexOutput& out) {
                         out.varyings[0] = in.attributes[1];
                         out.position = in.attributes[0];
                       },
                   .fragment = [](const KernelBindings&, const FragmentInput& in,
                                  FragmentOutput& out) { out.colors[0] = in.varyings[0]; },
                   .varyings = 1};
  const ShaderHandle shader = must(dev.create_shader(sd));
  GraphicsPipelineDesc g = state;
  g.name = "parity";
  g.shader = shader;
  g.vertex_layout.attributes[0] = {VertexFormat::float4, 0, 0};
  g.vertex_layout.attributes[1] = {VertexFormat::float4, 0, 16};
  g.vertex_layout.buffers[0] = {sizeof(Vertex), false};
  const PipelineHandle pipe = must(dev.create_graphics_pipeline(g));
  const TextureHandle color = must(dev.create_texture(
      {.name = "color", .format = Format::rgba32f, .width = kW, .height = kH, .usage = TextureUsage::render_target}));
  const TextureHandle depth = must(dev.create_texture(
      {.name = "depth", .format = Format::depth32f, .width = kW, .height = kH, .usage = TextureUsage::render_target}));
  FramebufferDesc fd{.name = "parity"};
  fd.colors[0] = {color};
  fd.depth = {depth};
  const FramebufferHandle fb = must(dev.create_framebuffer(fd));
  const BufferHandle vb = must(dev.create_buffer({.name = "vertices",
                                                  .size = vertices.size() * sizeof(Vertex),
                                                  .usage = BufferUsage::vertex,
                                                  .initial_data = std::as_bytes(std::span(vertices))}));
  CommandList cl("parity");
  RenderPassDesc rp{.framebuffer = fb};
  rp.colors[0] = {LoadOp::clear, {0.0f, 0.0f, 0.0f, 0.0f}};
  rp.depth_op = LoadOp::clear;
  cl.begin_render_pass(rp);
  cl.bind_pipeline(pipe);
  cl.bind_vertex_buffer(0, vb);
  cl.draw(static_cast<std::uint32_t>(vertices.size()));
  cl.end_render_pass();
  if (Status s = dev.submit(cl); !s.ok()) FAIL(s.error().message);
  Images out;
  const auto c = must(dev.read_texture(color));
  out.color.resize(c.size() / 4);
  std::memcpy(out.color.data(), c.data(), c.size());
  const auto d = must(dev.read_texture(depth));
  out.depth.resize(d.size() / 4);
  std::memcpy(out.depth.data(), d.data(), d.size());
  for (auto h : {vb}) (void)dev.destroy(h);
  (void)dev.destroy(fb);
  (void)dev.destroy(color);
  (void)dev.destroy(depth);
  (void)dev.destroy(pipe);
  (void)dev.destroy(shader);
  return out;
}

// Pixels whose 3x3 neighbourhood is not uniform in `img` (a triangle edge passes near them).
std::vector<bool> near_edge(const std::vector<float>& img) {
  std::vector<bool> edge(std::size_t{kW} * kH, false);
  for (std::uint32_t y = 0; y < kH; ++y)
    for (std::uint32_t x = 0; x < kW; ++x) {
      const float* p = &img[(std::size_t{y} * kW + x) * 4];
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = static_cast<int>(x) + dx, ny = static_cast<int>(y) + dy;
          if (nx < 0 || ny < 0 || nx >= static_cast<int>(kW) || ny >= static_cast<int>(kH)) continue;
          const float* q = &img[(static_cast<std::size_t>(ny) * kW + static_cast<std::size_t>(nx)) * 4];
          for (int c = 0; c < 4; ++c)
            if (std::abs(p[c] - q[c]) > 0.02f) edge[std::size_t{y} * kW + x] = true;
        }
    }
  return edge;
}

struct Comparison {
  std::size_t coverage_diffs = 0, coverage_diffs_off_edge = 0, compared = 0;
  double max_value_diff = 0, max_depth_diff = 0;
};

Comparison compare(const Images& gl, const Images& cpu) {
  Comparison r;
  const auto edge = near_edge(gl.color);
  for (std::size_t i = 0; i < std::size_t{kW} * kH; ++i) {
    double d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, static_cast<double>(std::abs(gl.color[4 * i + c] - cpu.color[4 * i + c])));
    // Smooth varyings differ by rounding (~1e-5); another triangle's random colour or the
    // background differs by far more except by chance, which only moves a pixel from the
    // coverage count to the value bound, where it would fail.
    if (d > 0.02) {
      ++r.coverage_diffs;
      r.coverage_diffs_off_edge += !edge[i];
      continue;
    }
    ++r.compared;
    r.max_value_diff = std::max(r.max_value_diff, d);
    r.max_depth_diff = std::max(r.max_depth_diff, static_cast<double>(std::abs(gl.depth[i] - cpu.depth[i])));
  }
  return r;
}

}  // namespace

TEST_CASE("random perspective triangles: llvmpipe and the null rasteriser agree pixel by pixel", "[gl][raster]") {
  auto gl = create_gl_device({});
  REQUIRE(gl.ok());
  jobs::JobSystem jobs({.worker_threads = 1});
  auto null = create_null_device({.jobs = &jobs, .record_trace = false});
  struct Case {
    const char* name;
    GraphicsPipelineDesc state;
  };
  GraphicsPipelineDesc depth_less;
  depth_less.depth = {.test = true, .write = true, .compare = CompareOp::less};
  GraphicsPipelineDesc culled = depth_less;
  culled.raster.cull = CullMode::back;
  GraphicsPipelineDesc additive;
  additive.blend[0] = BlendMode::additive;
  GraphicsPipelineDesc clamped = depth_less;
  clamped.depth.clamp = true;
  const Case cases[] = {{"depth less", depth_less}, {"back-face culling", culled}, {"additive, no depth", additive},
                        {"depth clamp", clamped}};
  for (const Case& c : cases) {
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      // Seeds 1, 2: triangles crossing the near plane and the viewport; seed 3: all inside.
      const auto scene = seed == 3 ? random_scene(seed, 60, 0.9f, -0.9f) : random_scene(seed, 60);
      const Images a = draw_on(**gl, scene, c.state);
      const Images b = draw_on(*null, scene, c.state);
      const Comparison r = compare(a, b);
      INFO(c.name << " seed " << seed << ": compared " << r.compared << ", coverage differences " << r.coverage_diffs
                  << " (" << r.coverage_diffs_off_edge << " away from edges), max value diff " << r.max_value_diff
                  << ", max depth diff " << r.max_depth_diff);
      CHECK(r.coverage_diffs <= 8);
      CHECK(r.coverage_diffs_off_edge == 0);
      CHECK(r.max_value_diff <= 5e-5);
      CHECK(r.max_depth_diff <= 1e-5);
    }
  }
}

namespace {

std::vector<std::uint8_t> core_frame(Device& dev, jobs::JobSystem& jobs) {
  scene::SceneData s = scene::build_pavilion(1);
  render::GpuScene gpu;
  REQUIRE(gpu.upload(dev, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  auto renderer = render::Renderer::create(dev, jobs, gpu, {.width = kW, .height = kH});
  REQUIRE(renderer.ok());
  render::FrameView view;
  REQUIRE(render::update_world_transforms(registry).ok());
  REQUIRE(render::extract_frame(registry, {inst->camera, kW, kH, 0, 0.0}, view).ok());
  REQUIRE((*renderer)->render(registry, view).ok());
  auto px = (*renderer)->read_output_rgba8();
  REQUIRE(px.ok());
  return *px;
}

}  // namespace

TEST_CASE("the core frame of the pavilion on llvmpipe and on the null device", "[gl][raster]") {
  auto gl = create_gl_device({});
  REQUIRE(gl.ok());
  jobs::JobSystem jobs({.worker_threads = 1});
  auto null = create_null_device({.jobs = &jobs, .record_trace = false});
  const auto a = core_frame(**gl, jobs);
  const auto b = core_frame(*null, jobs);
  REQUIRE(a.size() == b.size());
  // Not a trivial agreement: the frame has structure (see tests/unit/render/null_frame_image_test.cpp).
  std::size_t lit = 0, off_by_one = 0, beyond = 0, beyond_off_edge = 0;
  const auto at = [&](const std::vector<std::uint8_t>& img, int x, int y, int c) {
    return int(img[(static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)) * 4 + static_cast<std::size_t>(c)]);
  };
  for (int y = 0; y < static_cast<int>(kH); ++y)
    for (int x = 0; x < static_cast<int>(kW); ++x) {
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(at(a, x, y, c) - at(b, x, y, c)));
      lit += at(a, x, y, 0) + at(a, x, y, 1) + at(a, x, y, 2) > 15;
      if (d == 1) ++off_by_one;
      if (d <= 1) continue;
      ++beyond;
      bool edge = false;  // the GL image varies by more than 8/255 around the pixel
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = std::clamp(x + dx, 0, int(kW) - 1), ny = std::clamp(y + dy, 0, int(kH) - 1);
          for (int c = 0; c < 3; ++c) edge = edge || std::abs(at(a, nx, ny, c) - at(a, x, y, c)) > 8;
        }
      beyond_off_edge += !edge;
    }
  INFO("lit " << lit << ", off by 1/255: " << off_by_one << ", off by more: " << beyond << " (" << beyond_off_edge
              << " away from edges)");
  CHECK(lit > std::size_t{kW} * kH / 20);
  CHECK(beyond <= std::size_t{kW} * kH / 200);
  CHECK(beyond_off_edge == 0);
}

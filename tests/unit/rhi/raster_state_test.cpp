// Pipeline state on the null rasteriser: culling, blending, target formats, MRT, viewport, instancing, strips, indices, and the CPU-stage checks.
#include <algorithm>
#include <cmath>

#include "raster_test_util.hpp"
#include "rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

constexpr std::uint32_t kW = 16, kH = 16;

RasterVertex at(double x, double y, std::array<float, 4> c = {1, 0, 0, 1}) { return {clip_of_window(x, y, 0.5, kW, kH), c}; }

// A screen-covering triangle, counter-clockwise (or clockwise) in window coordinates.
std::vector<RasterVertex> big_triangle(bool ccw, std::array<float, 4> c = {1, 0, 0, 1}) {
  if (ccw) return {at(0, 0, c), at(2 * kW, 0, c), at(0, 2 * kH, c)};
  return {at(0, 0, c), at(0, 2 * kH, c), at(2 * kW, 0, c)};
}

float red_at(const std::vector<float>& img, std::uint32_t x, std::uint32_t y, std::uint32_t w = kW) {
  return img[(std::size_t{y} * w + x) * 4];
}

}  // namespace

TEST_CASE("culling follows the pipeline's cull mode and front face", "[null][raster]") {
  for (const CullMode cull : {CullMode::none, CullMode::back, CullMode::front})
    for (const FrontFace front : {FrontFace::ccw, FrontFace::cw})
      for (const bool ccw : {true, false}) {
        RasterRig rig(kW, kH, {Format::rgba32f}, Format::undefined,
                      nullptr, [](const KernelBindings&, const FragmentInput& in, FragmentOutput& out) {
                        out.colors[0] = {1, in.front_facing ? 1.0f : 0.0f, 0, 1};
                      });
        GraphicsPipelineDesc g;
        g.raster = {.cull = cull, .front_face = front};
        rig.draw(rig.pipeline(g), big_triangle(ccw));
        const auto img = rig.read_rgba32f();
        const bool is_front = ccw == (front == FrontFace::ccw);
        const bool drawn = cull == CullMode::none || (cull == CullMode::back) == is_front;
        INFO("cull " << static_cast<int>(cull) << " front " << static_cast<int>(front) << " ccw " << ccw);
        CHECK(red_at(img, 3, 3) == (drawn ? 1.0f : 0.0f));
        if (drawn) CHECK(img[(3 * kW + 3) * 4 + 1] == (is_front ? 1.0f : 0.0f));  // gl_FrontFacing
      }
}

TEST_CASE("blend modes: replace, additive and alpha give their closed forms", "[null][raster]") {
  // Background (0.2, 0.4, 0.6, 0.5); source (0.5, 0.25, 1.0, 0.25).
  const std::array<float, 4> bg{0.2f, 0.4f, 0.6f, 0.5f}, src{0.5f, 0.25f, 1.0f, 0.25f};
  for (const BlendMode mode : {BlendMode::replace, BlendMode::additive, BlendMode::alpha})
    for (const Format f : {Format::rgba32f, Format::rgba8}) {
      RasterRig rig(kW, kH, {f}, Format::undefined);
      GraphicsPipelineDesc g;
      g.blend[0] = mode;
      rig.draw(rig.pipeline(g), big_triangle(true, src), {}, bg);
      auto bytes = rig.dev->read_texture(rig.colors[0]);
      REQUIRE(bytes.ok());
      std::array<double, 4> expect{};
      std::array<double, 4> dst{};
      for (int c = 0; c < 4; ++c)  // an rgba8 target holds the background already rounded
        dst[c] = f == Format::rgba8 ? std::round(bg[c] * 255.0) / 255.0 : bg[c];
      for (int c = 0; c < 4; ++c) {
        const double s = src[c], d = dst[c], a = src[3];
        expect[c] = mode == BlendMode::replace ? s : mode == BlendMode::additive ? s + d : (c < 3 ? s * a + d * (1 - a) : a + d * (1 - a));
        if (f == Format::rgba8) expect[c] = std::round(std::min(expect[c], 1.0) * 255.0);
      }
      INFO("mode " << static_cast<int>(mode) << " format " << to_string(f));
      for (int c = 0; c < 4; ++c) {
        if (f == Format::rgba32f) {
          float v;
          std::memcpy(&v, bytes->data() + 4 * c, 4);
          CHECK(v == Approx(expect[c]).epsilon(1e-6));
        } else {
          CHECK(std::to_integer<int>((*bytes)[static_cast<std::size_t>(c)]) == static_cast<int>(expect[c]));
        }
      }
    }
}

TEST_CASE("every colour target format stores what imageStore would (round trip through readback)", "[null][raster]") {
  // Source (0.3, -0.7, 1.5, 65519.0): unorm clamps to [0,1] and rounds to /255; 16F rounds to
  // nearest even (65519 -> 65504); 32F keeps the value; r32ui truncates (0.3 -> 0); depth targets
  // are not colour targets.
  const std::array<float, 4> src{0.3f, -0.7f, 1.5f, 65519.0f};
  for (const Format f : {Format::r8, Format::rg8, Format::rgba8, Format::r16f, Format::rg16f, Format::rgba16f,
                         Format::r32f, Format::rg32f, Format::rgba32f, Format::r32ui}) {
    RasterRig rig(4, 4, {f}, Format::undefined);
    rig.draw(rig.pipeline({}), {at(0, 0, src), at(64, 0, src), at(0, 64, src)});
    auto bytes = rig.dev->read_texture(rig.colors[0]);
    REQUIRE(bytes.ok());
    const std::uint32_t n = channel_count(f);
    INFO("format " << to_string(f));
    for (std::uint32_t c = 0; c < n; ++c) {
      const double s = src[c];
      if (f == Format::r8 || f == Format::rg8 || f == Format::rgba8) {
        CHECK(std::to_integer<int>((*bytes)[c]) == static_cast<int>(std::lround(std::clamp(s, 0.0, 1.0) * 255)));
      } else if (is_float16(f)) {
        std::uint16_t h;
        std::memcpy(&h, bytes->data() + 2 * c, 2);
        const double expect[4] = {0.300048828125, -0.7001953125, 1.5, 65504.0};  // nearest binary16 values
        CHECK(static_cast<double>(half_to_float(h)) == expect[c]);
      } else if (f == Format::r32ui) {
        std::uint32_t u;
        std::memcpy(&u, bytes->data(), 4);
        CHECK(u == 0u);
      } else {
        float v;
        std::memcpy(&v, bytes->data() + 4 * c, 4);
        CHECK(v == src[c]);
      }
    }
  }
}

TEST_CASE("eight colour targets each get their own output", "[null][raster]") {
  std::vector<Format> formats(8, Format::rgba32f);
  RasterRig rig(kW, kH, formats, Format::undefined, nullptr,
                [](const KernelBindings&, const FragmentInput&, FragmentOutput& out) {
                  for (std::size_t i = 0; i < 8; ++i) out.colors[i] = {static_cast<float>(i), 0, 0, 1};
                });
  GraphicsPipelineDesc g;
  g.color_targets = 8;
  rig.draw(rig.pipeline(g), big_triangle(true));
  for (std::size_t i = 0; i < 8; ++i) CHECK(red_at(rig.read_rgba32f(i), 5, 9) == static_cast<float>(i));
}

TEST_CASE("the viewport maps NDC onto its rectangle and nothing lands outside it", "[null][raster]") {
  RasterRig rig(kW, kH, {Format::rgba32f}, Format::undefined);
  // A full-NDC quad drawn into the viewport (4, 2) 8 x 6.
  const auto v = [](float x, float y) { return RasterVertex{{x, y, 0, 1}, {1, 0, 0, 1}}; };
  rig.draw(rig.pipeline({}), {v(-1, -1), v(1, -1), v(1, 1), v(-1, -1), v(1, 1), v(-1, 1)}, {}, {0, 0, 0, 0}, 1.0f,
           false, {4, 2, 8, 6});
  const auto img = rig.read_rgba32f();
  for (std::uint32_t y = 0; y < kH; ++y)
    for (std::uint32_t x = 0; x < kW; ++x) CHECK(red_at(img, x, y) == ((x >= 4 && x < 12 && y >= 2 && y < 8) ? 1.0f : 0.0f));
}

TEST_CASE("indexed draws with uint16 indices, base vertex, instancing and strips", "[null][raster]") {
  // Two quads side by side, drawn as: (a) a strip of 4 vertices per instance with a per-instance
  // x offset, (b) uint16 indexed triangles with base_vertex. Each covers exactly its 8x16 half.
  const auto expect_halves = [](const std::vector<float>& img, float left, float right) {
    for (std::uint32_t y = 0; y < kH; ++y)
      for (std::uint32_t x = 0; x < kW; ++x) CHECK(red_at(img, x, y) == (x < 8 ? left : right));
  };
  auto dev = create_null_device({.record_trace = false});
  auto tex = dev->create_texture({.name = "c", .format = Format::rgba32f, .width = kW, .height = kH,
                                  .usage = TextureUsage::render_target});
  REQUIRE(tex.ok());
  auto fb = dev->create_framebuffer({.name = "fb", .colors = {Attachment{*tex}}});
  REQUIRE(fb.ok());
  auto shader = dev->create_shader(
      {.name = "instanced",
       .vertex = {kFakeVertexGlsl, {}},
       .fragment = {kFakeFragmentGlsl, {}},
       .cpu_raster = {.vertex =
                          [](const KernelBindings&, const VertexInput& in, VertexOutput& out) {
                            // location 0: quad corner (ndc of the left half), location 1: per-instance x offset
                            out.position = {in.attributes[0][0] + in.attributes[1][0], in.attributes[0][1], 0, 1};
                            out.varyings[0] = {static_cast<float>(in.instance_id + 1), 0, 0, 1};
                          },
                      .fragment = color_fragment(),
                      .varyings = 1}});
  REQUIRE(shader.ok());
  const std::vector<float> corners{-1, -1, 0, -1, -1, 1, 0, 1};  // strip order: bl, br, tl, tr
  const std::vector<float> offsets{0.0f, 1.0f};
  auto vb = dev->create_buffer({.name = "corners", .size = corners.size() * 4, .usage = BufferUsage::vertex,
                                .initial_data = bytes_of(corners)});
  auto ob = dev->create_buffer({.name = "offsets", .size = offsets.size() * 4, .usage = BufferUsage::vertex,
                                .initial_data = bytes_of(offsets)});
  // 3 padding entries, then two triangles of corners (br, tr, bl), (bl, tr, tl) shifted by one: base_vertex -1.
  const std::vector<std::uint16_t> idx{9, 9, 9, 2, 4, 1, 1, 4, 3};
  auto ib = dev->create_buffer({.name = "idx", .size = idx.size() * 2, .usage = BufferUsage::index,
                                .initial_data = bytes_of(idx)});
  REQUIRE((vb.ok() && ob.ok() && ib.ok()));
  GraphicsPipelineDesc g{.name = "instanced", .shader = *shader};
  g.vertex_layout.attributes[0] = {VertexFormat::float2, 0, 0};
  g.vertex_layout.attributes[1] = {VertexFormat::float1, 1, 0};
  g.vertex_layout.buffers[0] = {8, false};
  g.vertex_layout.buffers[1] = {4, true};
  g.primitive = Primitive::triangle_strip;
  g.raster.cull = CullMode::back;  // strips alternate winding; GL's rule keeps every triangle front-facing
  auto strip = dev->create_graphics_pipeline(g);
  g.primitive = Primitive::triangles;
  auto list = dev->create_graphics_pipeline(g);
  REQUIRE((strip.ok() && list.ok()));

  const auto run = [&](bool indexed) {
    CommandList cl("instanced");
    RenderPassDesc rp{.framebuffer = *fb};
    rp.colors[0].op = LoadOp::clear;
    cl.begin_render_pass(rp);
    cl.bind_pipeline(indexed ? *list : *strip);
    cl.bind_vertex_buffer(0, *vb);
    cl.bind_vertex_buffer(1, *ob);
    if (indexed) {
      cl.bind_index_buffer(*ib, IndexType::uint16);
      cl.draw_indexed(6, 2, 3, -1, 0);
    } else {
      cl.draw(4, 2);
    }
    cl.end_render_pass();
    REQUIRE(dev->submit(cl).ok());
    auto bytes = dev->read_texture(*tex);
    REQUIRE(bytes.ok());
    return as_vector<float>(*bytes);
  };
  expect_halves(run(false), 1.0f, 2.0f);
  expect_halves(run(true), 1.0f, 2.0f);
}

TEST_CASE("draws whose shader has no CPU stages leave the targets untouched", "[null][raster]") {
  auto dev = create_null_device({.record_trace = false});
  auto tex = dev->create_texture({.name = "c", .format = Format::rgba32f, .width = 4, .height = 4,
                                  .usage = TextureUsage::render_target});
  auto fb = dev->create_framebuffer({.name = "fb", .colors = {Attachment{*tex}}});
  auto shader = dev->create_shader({.name = "glsl-only", .vertex = {kFakeVertexGlsl, {}}, .fragment = {kFakeFragmentGlsl, {}}});
  REQUIRE((tex.ok() && fb.ok() && shader.ok()));
  auto pipe = dev->create_graphics_pipeline({.name = "glsl-only", .shader = *shader});
  REQUIRE(pipe.ok());
  CommandList cl("glsl-only");
  RenderPassDesc rp{.framebuffer = *fb};
  rp.colors[0] = {LoadOp::clear, {0.25f, 0.5f, 0.75f, 1.0f}};
  cl.begin_render_pass(rp);
  cl.bind_pipeline(*pipe);
  cl.draw(3);
  cl.end_render_pass();
  REQUIRE(dev->submit(cl).ok());
  CHECK(dev->draw_count() == 1);
  const auto px = as_vector<float>(*dev->read_texture(*tex));
  for (std::size_t i = 0; i < px.size(); i += 4) CHECK((px[i] == 0.25f && px[i + 1] == 0.5f && px[i + 2] == 0.75f));
}

TEST_CASE("create_shader rejects CPU stages that do not mirror the GLSL stages", "[null][raster]") {
  auto dev = create_null_device({.record_trace = false});
  const auto vs = pass_through_vertex();
  const auto fs = color_fragment();
  const StageSource v{kFakeVertexGlsl, {}}, f{kFakeFragmentGlsl, {}};
  const StageSource c{"#version 450 core\nlayout(local_size_x = 1) in;\nvoid main() {}\n", {}};
  CHECK(code_of(dev->create_shader({.name = "cs", .compute = c, .cpu_raster = {.vertex = vs}})) ==
        ErrorCode::shader_mixed_stages);
  CHECK(code_of(dev->create_shader({.name = "gs", .vertex = v, .geometry = v, .fragment = f,
                                    .cpu_raster = {.vertex = vs, .fragment = fs}})) == ErrorCode::unsupported);
  CHECK(code_of(dev->create_shader({.name = "no-vs", .vertex = v, .fragment = f, .cpu_raster = {.fragment = fs}})) ==
        ErrorCode::shader_no_stage);
  CHECK(code_of(dev->create_shader({.name = "no-fs", .vertex = v, .fragment = f, .cpu_raster = {.vertex = vs}})) ==
        ErrorCode::shader_no_stage);
  CHECK(code_of(dev->create_shader({.name = "extra-fs", .vertex = v, .cpu_raster = {.vertex = vs, .fragment = fs}})) ==
        ErrorCode::shader_no_stage);
  CHECK(code_of(dev->create_shader({.name = "varyings", .vertex = v, .fragment = f,
                                    .cpu_raster = {.vertex = vs, .fragment = fs, .varyings = 9}})) == ErrorCode::unsupported);
  // Valid: both twins; a depth-only shader with a vertex twin; varyings 0 and 8.
  CHECK(dev->create_shader({.name = "ok", .vertex = v, .fragment = f, .cpu_raster = {.vertex = vs, .fragment = fs}}).ok());
  CHECK(dev->create_shader({.name = "depth-only", .vertex = v, .cpu_raster = {.vertex = vs}}).ok());
  CHECK(dev->create_shader({.name = "v0", .vertex = v, .fragment = f, .cpu_raster = {.vertex = vs, .fragment = fs, .varyings = 0}}).ok());
  CHECK(dev->create_shader({.name = "v8", .vertex = v, .fragment = f, .cpu_raster = {.vertex = vs, .fragment = fs, .varyings = 8}}).ok());
}

TEST_CASE("fragment discard writes neither colour nor depth", "[null][raster]") {
  RasterRig rig(kW, kH, {Format::rgba32f}, Format::depth32f, nullptr,
                [](const KernelBindings&, const FragmentInput& in, FragmentOutput& out) {
                  out.colors[0] = {1, 0, 0, 1};
                  out.discard = in.x < 8.0f;  // left half
                });
  GraphicsPipelineDesc g;
  g.depth = {.test = true, .write = true, .compare = CompareOp::less};
  rig.draw(rig.pipeline(g), big_triangle(true));
  const auto img = rig.read_rgba32f();
  const auto depth = rig.read_depth();
  for (std::uint32_t y = 0; y < kH; ++y)
    for (std::uint32_t x = 0; x < kW; ++x) {
      CHECK(red_at(img, x, y) == (x < 8 ? 0.0f : 1.0f));
      CHECK(depth[std::size_t{y} * kW + x] == (x < 8 ? 1.0f : 0.5f));
    }
}

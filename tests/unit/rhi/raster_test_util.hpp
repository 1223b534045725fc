// Helpers of the null-rasteriser tests: a target + framebuffer, a pass-through CPU shader and a one-call triangle draw.
#pragma once

#include <array>
#include <catch2/catch.hpp>
#include <cstring>
#include <memory>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"

namespace brume::rhi::test {

// One vertex as the pass-through shader reads it: clip position at location 0, a colour at location 1.
struct RasterVertex {
  std::array<float, 4> position;  // clip space
  std::array<float, 4> color;
};

// Clip position of window point (x, y) in pixels on a w x h viewport at window depth z, scaled by clip w.
inline std::array<float, 4> clip_of_window(double x, double y, double z, std::uint32_t w, std::uint32_t h,
                                           double clip_w = 1.0) {
  return {static_cast<float>((2.0 * x / w - 1.0) * clip_w), static_cast<float>((2.0 * y / h - 1.0) * clip_w),
          static_cast<float>((2.0 * z - 1.0) * clip_w), static_cast<float>(clip_w)};
}

// The pass-through vertex kernel (position from location 0, varyings[0] = location 1).
inline CpuVertexKernel pass_through_vertex() {
  return [](const KernelBindings&, const VertexInput& in, VertexOutput& out) {
    out.position = in.attributes[0];
    out.varyings[0] = in.attributes[1];
  };
}
// Writes the interpolated colour to every target.
inline CpuFragmentKernel color_fragment() {
  return [](const KernelBindings&, const FragmentInput& in, FragmentOutput& out) {
    for (auto& c : out.colors) c = in.varyings[0];
  };
}

inline constexpr std::string_view kFakeVertexGlsl = "#version 450 core\nvoid main() {}\n";
inline constexpr std::string_view kFakeFragmentGlsl = "#version 450 core\nvoid main() {}\n";

struct RasterRig {
  std::unique_ptr<NullDevice> dev;
  std::uint32_t width = 0, height = 0;
  std::vector<TextureHandle> colors;
  TextureHandle depth{};
  FramebufferHandle fb{};
  ShaderHandle shader{};

  // `color_formats` targets (and a depth target unless `depth_format` is undefined), cleared by each draw_* call's pass.
  RasterRig(std::uint32_t w, std::uint32_t h, std::vector<Format> color_formats, Format depth_format,
            jobs::JobSystem* jobs = nullptr, CpuFragmentKernel fragment = color_fragment())
      : width(w), height(h) {
    dev = create_null_device({.jobs = jobs, .record_trace = false});
    FramebufferDesc fd{.name = "raster-test"};
    for (std::size_t i = 0; i < color_formats.size(); ++i) {
      auto t = dev->create_texture({.name = "color", .format = color_formats[i], .width = w, .height = h,
                                    .usage = TextureUsage::render_target | TextureUsage::sampled});
      REQUIRE(t.ok());
      colors.push_back(*t);
      fd.colors[i].texture = *t;
    }
    if (depth_format != Format::undefined) {
      auto d = dev->create_texture(
          {.name = "depth", .format = depth_format, .width = w, .height = h, .usage = TextureUsage::render_target});
      REQUIRE(d.ok());
      depth = *d;
      fd.depth.texture = depth;
    }
    auto f = dev->create_framebuffer(fd);
    REQUIRE(f.ok());
    fb = *f;
    auto s = dev->create_shader({.name = "pass-through",
                                 .vertex = {kFakeVertexGlsl, {}},
                                 .fragment = {kFakeFragmentGlsl, {}},
                                 .cpu_raster = {.vertex = pass_through_vertex(), .fragment = std::move(fragment), .varyings = 1}});
    REQUIRE(s.ok());
    shader = *s;
  }

  [[nodiscard]] PipelineHandle pipeline(GraphicsPipelineDesc g) const {
    g.shader = shader;
    g.vertex_layout.attributes[0] = {VertexFormat::float4, 0, 0};
    g.vertex_layout.attributes[1] = {VertexFormat::float4, 0, 16};
    g.vertex_layout.buffers[0] = {sizeof(RasterVertex), false};
    if (g.color_targets == 1) g.color_targets = static_cast<std::uint32_t>(colors.size());
    auto p = dev->create_graphics_pipeline(g);
    REQUIRE(p.ok());
    return *p;
  }

  // Clears colour to `clear` and depth to `clear_depth`, then draws `vertices` (a triangle list unless
  // the pipeline says otherwise); `indices` empty = non-indexed.
  void draw(PipelineHandle p, const std::vector<RasterVertex>& vertices, const std::vector<std::uint32_t>& indices = {},
            std::array<float, 4> clear = {0, 0, 0, 0}, float clear_depth = 1.0f, bool load = false,
            Viewport viewport = {}) {
    auto vb = dev->create_buffer({.name = "vertices",
                                  .size = vertices.size() * sizeof(RasterVertex),
                                  .usage = BufferUsage::vertex,
                                  .initial_data = std::as_bytes(std::span(vertices))});
    REQUIRE(vb.ok());
    BufferHandle ib{};
    if (!indices.empty()) {
      auto b = dev->create_buffer({.name = "indices",
                                   .size = indices.size() * 4,
                                   .usage = BufferUsage::index,
                                   .initial_data = std::as_bytes(std::span(indices))});
      REQUIRE(b.ok());
      ib = *b;
    }
    CommandList cl("raster-test");
    RenderPassDesc rp{.framebuffer = fb, .viewport = viewport};
    for (std::size_t i = 0; i < colors.size(); ++i) rp.colors[i] = {load ? LoadOp::load : LoadOp::clear, clear};
    rp.depth_op = load ? LoadOp::load : LoadOp::clear;
    rp.clear_depth = clear_depth;
    cl.begin_render_pass(rp);
    cl.bind_pipeline(p);
    cl.bind_vertex_buffer(0, *vb);
    if (ib.valid()) {
      cl.bind_index_buffer(ib, IndexType::uint32);
      cl.draw_indexed(static_cast<std::uint32_t>(indices.size()));
    } else {
      cl.draw(static_cast<std::uint32_t>(vertices.size()));
    }
    cl.end_render_pass();
    const Status s = dev->submit(cl);
    INFO((s.ok() ? std::string() : s.error().message));
    REQUIRE(s.ok());
    REQUIRE(dev->destroy(*vb).ok());
    if (ib.valid()) REQUIRE(dev->destroy(ib).ok());
  }

  // Target i as floats, 4 per texel (row 0 = the bottom row, as GL reads back).
  [[nodiscard]] std::vector<float> read_rgba32f(std::size_t i = 0) const {
    auto bytes = dev->read_texture(colors[i]);
    REQUIRE(bytes.ok());
    std::vector<float> v(bytes->size() / 4);
    std::memcpy(v.data(), bytes->data(), v.size() * 4);
    return v;
  }
  [[nodiscard]] std::vector<float> read_depth() const {
    auto bytes = dev->read_texture(depth);
    REQUIRE(bytes.ok());
    std::vector<float> v(bytes->size() / 4);
    std::memcpy(v.data(), bytes->data(), v.size() * 4);
    return v;
  }
};

}  // namespace brume::rhi::test

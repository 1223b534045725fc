// Benchmarks of engine/rhi: recording + validating + tracing command lists on the null device.
#include <benchmark/benchmark.h>

#include <vector>

#include "brume/rhi/null/null_device.hpp"

namespace {

using namespace brume::rhi;

constexpr std::string_view kVertex = "#version 450 core\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n";
constexpr std::string_view kFragment = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";

struct Scene {
  std::unique_ptr<NullDevice> dev;
  BufferHandle vb, ib;
  PipelineHandle pipe;
  FramebufferHandle fb;
};

Scene make_scene(bool trace) {
  Scene s;
  s.dev = create_null_device({.record_trace = trace});
  s.vb = *s.dev->create_buffer({.name = "vb", .size = 1 << 20, .usage = BufferUsage::vertex});
  s.ib = *s.dev->create_buffer({.name = "ib", .size = 1 << 20, .usage = BufferUsage::index});
  const ShaderHandle sh = *s.dev->create_shader({.name = "mesh", .vertex = {kVertex, {}}, .fragment = {kFragment, {}}});
  GraphicsPipelineDesc pd{.name = "mesh", .shader = sh, .depth = {.test = true, .write = true}};
  pd.vertex_layout.attributes[0] = {VertexFormat::float3, 0, 0};
  pd.vertex_layout.buffers[0] = {12, false};
  s.pipe = *s.dev->create_graphics_pipeline(pd);
  const TextureHandle color = *s.dev->create_texture(
      {.name = "color", .format = Format::rgba16f, .width = 256, .height = 256, .usage = TextureUsage::render_target});
  const TextureHandle depth = *s.dev->create_texture(
      {.name = "depth", .format = Format::depth32f, .width = 256, .height = 256, .usage = TextureUsage::render_target});
  FramebufferDesc fd{.name = "fb"};
  fd.colors[0] = {color};
  fd.depth = {depth};
  s.fb = *s.dev->create_framebuffer(fd);
  return s;
}

// Per draw: a vertex-buffer bind at a new offset and an indexed draw (what a mesh loop records).
void record_draws(benchmark::State& state, bool trace) {
  Scene s = make_scene(trace);
  CommandList cl;
  for (auto _ : state) {
    cl.reset("draws");
    cl.begin_render_pass({.framebuffer = s.fb});
    cl.bind_pipeline(s.pipe);
    cl.bind_index_buffer(s.ib, IndexType::uint32);
    for (std::uint32_t i = 0; i < 10000; ++i) {
      cl.bind_vertex_buffer(0, s.vb, (i % 64) * 1200);
      cl.draw_indexed(36, 1, (i % 128) * 36);
    }
    cl.end_render_pass();
    if (!s.dev->submit(cl).ok()) state.SkipWithError("submit failed");
    s.dev->clear_trace();
  }
  state.SetItemsProcessed(state.iterations() * 10000);
}

void rhi_null_record_10k_draws(benchmark::State& state) { record_draws(state, true); }
void rhi_null_record_10k_draws_no_trace(benchmark::State& state) { record_draws(state, false); }
BENCHMARK(rhi_null_record_10k_draws)->Name("rhi/null/record/10k_draws")->Unit(benchmark::kMillisecond);
BENCHMARK(rhi_null_record_10k_draws_no_trace)
    ->Name("rhi/null/record/10k_draws_no_trace")
    ->Unit(benchmark::kMillisecond);

}  // namespace

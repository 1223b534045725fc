// The null device's canonical trace: deterministic for repeated frames and thread counts, free of raw handle bits.
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;

namespace {

constexpr std::string_view kScale = "#version 450 core\nlayout(local_size_x = 32) in;\nvoid main() {}\n";
constexpr std::string_view kVertex = "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";

struct Frame {
  BufferHandle grid, params;
  TextureHandle target;
  FramebufferHandle fb;
  PipelineHandle scale, draw;
  TimerHandle timer;
};

// out[i] = in[i] * k + i, over a 4096-float grid: each invocation owns one element.
void scale_kernel(const KernelContext& k, std::uint32_t begin, std::uint32_t end) {
  const auto grid = k.bindings.storage<float>(0);
  const float s = k.bindings.uniform<float>(1);
  for (std::uint32_t i = begin; i < end; ++i) grid[i] = grid[i] * s + static_cast<float>(i);
}

Frame make_resources(Device& dev) {
  Frame f;
  std::vector<float> init(4096);
  for (std::size_t i = 0; i < init.size(); ++i) init[i] = 0.25f * static_cast<float>(i % 7);
  f.grid = *dev.create_buffer({.name = "grid", .size = 4096 * 4, .usage = BufferUsage::storage,
                               .initial_data = test::bytes_of(init)});
  f.target = *dev.create_texture({.name = "target", .format = Format::rgba16f, .width = 32, .height = 32,
                                  .usage = TextureUsage::render_target});
  FramebufferDesc fd{.name = "fb"};
  fd.colors[0] = {f.target};
  f.fb = *dev.create_framebuffer(fd);
  const ShaderHandle cs = *dev.create_shader({.name = "scale", .compute = {kScale, {}}, .cpu_kernel = scale_kernel});
  f.scale = *dev.create_compute_pipeline({.name = "scale", .shader = cs});
  const ShaderHandle vs = *dev.create_shader({.name = "tri", .vertex = {kVertex, {}}});
  f.draw = *dev.create_graphics_pipeline({.name = "tri", .shader = vs, .blend = {BlendMode::additive}});
  f.timer = *dev.create_timer("frame");
  return f;
}

void record_frame(CommandList& cl, const Frame& f) {
  cl.begin_timer(f.timer);
  cl.push_debug_group("simulate");
  cl.bind_pipeline(f.scale);
  cl.bind_storage_buffer(0, f.grid);
  cl.push_uniforms(1, 0.5f);
  cl.dispatch(4096 / 32);
  cl.barrier(BarrierFlags::storage_buffer);
  cl.pop_debug_group();
  RenderPassDesc pass{.framebuffer = f.fb};
  pass.colors[0] = {LoadOp::clear, {0.0f, 0.0f, 0.0f, 1.0f}};
  cl.begin_render_pass(pass);
  cl.bind_pipeline(f.draw);
  for (std::uint32_t i = 0; i < 10; ++i) cl.draw(3, 1, 3 * i);
  cl.end_render_pass();
  cl.end_timer(f.timer);
}

struct RunResult {
  std::string trace;
  std::uint64_t hash = 0;
  std::vector<float> grid;
};

RunResult run(jobs::JobSystem* js, int frames) {
  auto dev = create_null_device({.jobs = js, .kernel_grain = 64});
  const Frame f = make_resources(*dev);
  RunResult r;
  for (int i = 0; i < frames; ++i) {
    CommandList cl("frame");
    record_frame(cl, f);
    REQUIRE(dev->submit(cl).ok());
  }
  r.trace = std::string(dev->trace());
  r.hash = dev->trace_hash();
  r.grid = test::as_vector<float>(*dev->read_buffer(f.grid));
  return r;
}

}  // namespace

TEST_CASE("The same frame recorded twice gives the same trace text and hash", "[null][rhi]") {
  auto dev = create_null_device({});
  const Frame f = make_resources(*dev);
  std::string traces[2];
  std::uint64_t hashes[2];
  for (int i = 0; i < 2; ++i) {
    dev->clear_trace();
    CommandList cl("frame");
    record_frame(cl, f);
    REQUIRE(dev->submit(cl).ok());
    traces[i] = std::string(dev->trace());
    hashes[i] = dev->trace_hash();
  }
  CHECK(!traces[0].empty());
  CHECK(traces[0] == traces[1]);
  CHECK(hashes[0] == hashes[1]);
  CHECK(hashes[0] == fnv1a64(traces[0]));
}

TEST_CASE("1 and 2 threads give identical traces and bit-identical kernel output", "[null][rhi]") {
  // Each invocation writes only its own element and parallel_for's chunks depend only on
  // (count, grain), so the thread count cannot change a single bit.
  jobs::JobSystem serial({.worker_threads = 0});
  jobs::JobSystem two({.worker_threads = 1});
  REQUIRE(two.thread_count() == 2);
  const RunResult a = run(&serial, 3);
  const RunResult b = run(&two, 3);
  const RunResult c = run(nullptr, 3);
  CHECK(a.hash == b.hash);
  CHECK(a.trace == b.trace);
  CHECK(a.hash == c.hash);
  CHECK(a.grid == b.grid);  // exact float equality: same operations in the same order per element
  CHECK(a.grid == c.grid);
  // And the kernel really ran three times: g3 = ((g0*s + i)*s + i)*s + i with s = 0.5, which is
  // exact in float for these small dyadic values.
  for (std::uint32_t i : {0u, 1u, 6u, 4095u}) {
    const float g0 = 0.25f * static_cast<float>(i % 7);
    const float fi = static_cast<float>(i);
    const float g3 = ((g0 * 0.5f + fi) * 0.5f + fi) * 0.5f + fi;
    CHECK(a.grid[i] == g3);
  }
}

TEST_CASE("The trace names resources by creation order, not by handle bits", "[null][rhi]") {
  // Device B creates and destroys scratch buffers first, so its handles have other indices and
  // generations; the frame's lines must still be the same text as on a fresh device A.
  auto a = create_null_device({});
  auto b = create_null_device({});
  for (int i = 0; i < 3; ++i) {
    auto h = *b->create_buffer({.name = "scratch", .size = 4, .usage = BufferUsage::uniform});
    REQUIRE(b->destroy(h).ok());
  }
  const BufferHandle ba = *a->create_buffer({.name = "x", .size = 64, .usage = BufferUsage::storage});
  const BufferHandle bb = *b->create_buffer({.name = "x", .size = 64, .usage = BufferUsage::storage});
  CHECK(ba.bits() != bb.bits());
  a->clear_trace();
  b->clear_trace();
  for (auto* d : {a.get(), b.get()}) {
    CommandList cl("copy");
    cl.copy_buffer(d == a.get() ? ba : bb, 0, d == a.get() ? ba : bb, 32, 16);
    REQUIRE(d->submit(cl).ok());
  }
  // Hand-written expectation of the format: a's buffer is its buf0, b's is its buf3.
  CHECK(a->trace() == "submit 'copy' 1 commands\n  copy_buffer buf0+0 buf0+32 16B\n");
  CHECK(b->trace() == "submit 'copy' 1 commands\n  copy_buffer buf3+0 buf3+32 16B\n");
}

TEST_CASE("A trace line records creation parameters and inline data hashes", "[null][rhi]") {
  auto dev = create_null_device({});
  const std::string_view text = "foobar";
  const auto data = std::as_bytes(std::span(text));
  (void)*dev->create_buffer({.name = "u", .size = 6, .usage = BufferUsage::uniform | BufferUsage::storage,
                             .initial_data = data});
  // Published FNV-1a 64 test vectors: "a" -> 0xaf63dc4c8601ec8c, "foobar" -> 0x85944171f73967e8.
  CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(fnv1a64("foobar") == 0x85944171f73967e8ull);
  CHECK(dev->trace() == "create_buffer buf0 'u' size=6 usage=uniform|storage data=85944171f73967e8\n");
}

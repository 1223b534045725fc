// The derived barriers on the null device: a compute store sampled by a later pass passes the device's missing-barrier check, and fails it without them.
//
// The null device replays GL's rule for incoherent shader stores (engine/rhi: a later access
// sees a store only after a barrier with its kind's bit) and rejects a list that breaks it with
// missing_barrier. Here the graph alone decides where barriers go: the passes record none.
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <vector>

#include "brume/graph/frame_graph.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/rhi/command_list.hpp"
#include "brume/rhi/errors.hpp"
#include "brume/rhi/null/null_device.hpp"

using namespace brume;

namespace {

constexpr std::string_view kCompute = "#version 450 core\nlayout(local_size_x = 1) in;\nvoid main() {}\n";
constexpr std::uint32_t kSize = 4;

// fog-inject's twin: texel (x, y) of image 0 gets red = 10 x + y + frame (uniform 0).
void inject_kernel(const rhi::KernelContext& k, std::uint32_t begin, std::uint32_t end) {
  const auto frame = k.bindings.uniform<float>(0);
  for (std::uint32_t i = begin; i < end; ++i) {
    const rhi::Uint3 id = k.grid.global_id(i);
    const float red = 10.0f * static_cast<float>(id.x) + static_cast<float>(id.y) + frame;
    k.bindings.images[0].store(id.x, id.y, 0, {red, 0.0f, 0.0f, 1.0f});
  }
}

// fog-gather's twin: word i of storage buffer 0 gets the red channel of texel i of texture 0.
void gather_kernel(const rhi::KernelContext& k, std::uint32_t begin, std::uint32_t end) {
  const rhi::KernelImage& t = k.bindings.textures[0];
  const std::span<float> out = k.bindings.storage<float>(0);
  for (std::uint32_t i = begin; i < end; ++i) out[i] = t.load(i % t.width, i / t.width)[0];
}

struct Setup {
  std::unique_ptr<rhi::NullDevice> device = rhi::create_null_device();
  rhi::PipelineHandle inject, gather;
  rhi::SamplerHandle nearest;
  rhi::BufferHandle result;

  Setup() {
    const auto si = device->create_shader({.name = "fog-inject", .compute = {kCompute, {}}, .cpu_kernel = inject_kernel});
    const auto sg = device->create_shader({.name = "fog-gather", .compute = {kCompute, {}}, .cpu_kernel = gather_kernel});
    REQUIRE(si.ok());
    REQUIRE(sg.ok());
    inject = *device->create_compute_pipeline({.name = "fog-inject", .shader = *si});
    gather = *device->create_compute_pipeline({.name = "fog-gather", .shader = *sg});
    nearest = *device->create_sampler(
        {.name = "nearest", .min_filter = rhi::Filter::nearest, .mag_filter = rhi::Filter::nearest});
    result = *device->create_buffer(
        {.name = "fog-result", .size = kSize * kSize * sizeof(float), .usage = rhi::BufferUsage::storage});
  }
};

struct InjectData {
  graph::TextureHandle density;
};
struct GatherData {
  graph::TextureHandle density;
  graph::BufferHandle result;
};

// One frame: fog-inject stores into a transient, fog-gather samples it into an imported buffer.
// Returns the backend's submit status.
Status run_frame(graph::FrameGraph& g, render::RhiFrameBackend& backend, const Setup& s, float frame) {
  g.reset();
  graph::TextureDesc desc;
  desc.width = desc.height = kSize;
  desc.format = graph::TextureFormat::kRGBA32F;
  const rhi::PipelineHandle inject = s.inject, gather = s.gather;
  const rhi::SamplerHandle nearest = s.nearest;
  const auto& in = g.add_pass<InjectData>(
      "fog-inject",
      [&](graph::PassBuilder& b, InjectData& d) {
        d.density = b.write(b.create_texture("fog-density", desc), graph::TextureUsage::storage_write);
      },
      [inject, frame](const InjectData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        cl.bind_pipeline(inject);
        cl.push_uniforms(0, std::array<float, 4>{frame, 0.0f, 0.0f, 0.0f});
        cl.bind_image(0, render::texture_of(res.texture(d.density)), 0, rhi::ImageAccess::write_only);
        cl.dispatch(kSize, kSize);
      });
  graph::BufferDesc out_desc;
  out_desc.size = kSize * kSize * sizeof(float);
  const graph::BufferHandle result = g.import_buffer("fog-result", out_desc, render::id_of(s.result));
  (void)g.add_pass<GatherData>(
      "fog-gather",
      [&](graph::PassBuilder& b, GatherData& d) {
        d.density = b.read(in.density, graph::TextureUsage::sampled);
        d.result = b.write(result, graph::BufferUsage::storage_write);
      },
      [gather, nearest](const GatherData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        cl.bind_pipeline(gather);
        cl.bind_texture(0, render::texture_of(res.texture(d.density)), nearest);
        cl.bind_storage_buffer(0, render::buffer_of(res.buffer(d.result)), 0, 0, rhi::StorageAccess::write_only);
        cl.dispatch(kSize * kSize);
      });
  BRUME_TRY(g.compile());
  backend.begin_frame(g.frame(), static_cast<std::uint32_t>(g.execution_order().size()));
  g.execute(graph::ExecuteDesc{nullptr, &backend, &backend});
  return backend.take_submit_status();
}

std::vector<float> read_result(const Setup& s) {
  auto bytes = s.device->read_buffer(s.result);
  REQUIRE(bytes.ok());
  std::vector<float> out(kSize * kSize);
  std::memcpy(out.data(), bytes->data(), out.size() * sizeof(float));
  return out;
}

}  // namespace

TEST_CASE("graph barriers on the null device: compute store then sample runs clean, frame after frame", "[null]") {
  Setup s;
  render::RhiFrameBackend backend(*s.device);
  graph::FrameGraph g(backend);
  for (int frame = 0; frame < 3; ++frame) {
    INFO("frame " << frame);
    const Status st = run_frame(g, backend, s, static_cast<float>(frame));
    INFO((st.ok() ? std::string() : st.error().message));
    REQUIRE(st.ok());
    CHECK(g.pass(1).barriers.before == graph::BarrierFlags::texture_fetch);
    // The readback below is a transfer of what fog-gather stored: the frame-end barrier covers it.
    const std::vector<float> got = read_result(s);
    for (std::uint32_t i = 0; i < kSize * kSize; ++i) {
      const float want = 10.0f * static_cast<float>(i % kSize) + static_cast<float>(i / kSize) + static_cast<float>(frame);
      CHECK(got[i] == want);
    }
  }
  CHECK(s.device->dispatch_count() == 6);
}

TEST_CASE("graph barriers on the null device: without the derived barriers the device reports missing_barrier", "[null]") {
  Setup s;
  render::RhiFrameBackend backend(*s.device);
  backend.set_record_barriers(false);
  graph::FrameGraph g(backend);
  const Status st = run_frame(g, backend, s, 0.0f);
  REQUIRE_FALSE(st.ok());
  CHECK(rhi::error_code(st.error()) == rhi::ErrorCode::missing_barrier);
  CHECK(st.error().message.find("fog-gather") != std::string::npos);
}

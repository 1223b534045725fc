// Benchmarks of engine/graph: compiling a 100-pass, 300-resource frame (culling, ordering, aliasing, pool).
#include <benchmark/benchmark.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "brume/graph/frame_graph.hpp"

namespace {

using namespace brume::graph;

class CountingAllocator final : public ResourceAllocator {
 public:
  brume::Result<std::uint64_t> create_texture(const TextureDesc&, TextureUsage, std::string_view) override {
    return ++next_;
  }
  brume::Result<std::uint64_t> create_buffer(const BufferDesc&, BufferUsage, std::string_view) override {
    return ++next_;
  }
  void destroy_texture(std::uint64_t) override {}
  void destroy_buffer(std::uint64_t) override {}

 private:
  std::uint64_t next_ = 0;
};

struct Outputs {
  std::array<TextureHandle, 3> t;
};

constexpr int kPasses = 100;

// 100 passes, each creating and writing 3 textures (300 transients, 4 descs and usages). Pass i
// reads the first output of the last kept pass and the second output of the one before; every
// 10th pass is a debug view nobody reads (culled); the last pass writes the imported backbuffer.
void build_frame(FrameGraph& g, const std::vector<std::string>& names) {
  std::array<TextureDesc, 4> descs{};
  descs[0].width = 1920, descs[0].height = 1080, descs[0].format = TextureFormat::kRGBA16F;
  descs[1].width = 960, descs[1].height = 540, descs[1].format = TextureFormat::kRGBA16F;
  descs[2].width = 1920, descs[2].height = 1080, descs[2].format = TextureFormat::kDepth32F;
  descs[3].dimension = TextureDimension::k3D, descs[3].width = 160, descs[3].height = 90, descs[3].depth = 64;
  // Targets for the 2-D descs; the volume is filled by a compute pass (its readers get barriers).
  constexpr std::array<TextureUsage, 4> usages = {TextureUsage::color_target, TextureUsage::color_target,
                                                  TextureUsage::depth_target, TextureUsage::storage_write};
  const TextureHandle back = g.import_texture("core-backbuffer", descs[0], 1u << 30);
  std::vector<const Outputs*> kept;
  for (int i = 0; i < kPasses; ++i) {
    const bool debug = i % 10 == 9;
    const Outputs& o = g.add_pass<Outputs>(
        names[static_cast<std::size_t>(i)],
        [&](PassBuilder& b, Outputs& d) {
          if (!kept.empty()) b.read(kept.back()->t[0], TextureUsage::sampled);
          if (kept.size() >= 2) b.read(kept[kept.size() - 2]->t[1], TextureUsage::sampled);
          for (int k = 0; k < 3; ++k) {
            const std::size_t r = static_cast<std::size_t>(i * 3 + k);
            d.t[static_cast<std::size_t>(k)] =
                b.write(b.create_texture(names[kPasses + r], descs[r % 4]), usages[r % 4]);
          }
          if (i == kPasses - 1) (void)b.write(back, TextureUsage::color_target);
        },
        [](const Outputs&, const PassResources&, ExecuteContext&) {});
    if (!debug) kept.push_back(&o);
  }
}

std::vector<std::string> make_names() {
  std::vector<std::string> names;
  for (int i = 0; i < kPasses; ++i) names.push_back("bench-pass-" + std::to_string(i));
  for (int r = 0; r < 3 * kPasses; ++r) names.push_back("bench-tex-" + std::to_string(r));
  return names;
}

void graph_compile_100(benchmark::State& state) {
  CountingAllocator alloc;
  FrameGraph g(alloc);
  const std::vector<std::string> names = make_names();
  build_frame(g, names);
  if (!g.compile().ok()) {
    state.SkipWithError("compile failed");
    return;
  }
  for (auto _ : state) {
    brume::Status st = g.compile();  // idempotent within a frame: the same work every iteration
    benchmark::DoNotOptimize(st);
  }
  std::set<std::uint64_t> ids;
  int culled = 0;
  for (std::uint32_t r = 0; r < g.resource_count(); ++r)
    if (g.resource(r).used && g.resource(r).origin == ResourceOrigin::kTransient) ids.insert(g.resource(r).backend_id);
  for (std::uint32_t p = 0; p < g.pass_count(); ++p) culled += g.pass(p).culled ? 1 : 0;
  state.counters["culled_passes"] = culled;
  state.counters["physical_textures"] = static_cast<double>(ids.size());
  state.counters["resources"] = g.resource_count();
}
BENCHMARK(graph_compile_100)->Name("graph/compile/100")->Unit(benchmark::kMicrosecond);

// The whole per-frame CPU cost of the graph before execution: reset, declare, compile.
void graph_build_compile_100(benchmark::State& state) {
  CountingAllocator alloc;
  FrameGraph g(alloc);
  const std::vector<std::string> names = make_names();
  for (auto _ : state) {
    g.reset();
    build_frame(g, names);
    brume::Status st = g.compile();
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(graph_build_compile_100)->Name("graph/build_compile/100")->Unit(benchmark::kMicrosecond);

}  // namespace

// The null rasteriser is deterministic: bit-identical targets for 0, 1, 2 and 3 worker threads, and on every run.
#include <random>

#include "raster_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

constexpr std::uint32_t kW = 150, kH = 90;  // not a multiple of the 32-pixel tile

// Hundreds of overlapping triangles, additively blended into rgba32f (float addition is not
// associative, so any change of per-pixel order would change bits) and depth-tested into a
// second draw; returns the bytes of both targets and the depth buffer.
std::vector<std::byte> render(std::uint32_t workers) {
  jobs::JobSystem js({.worker_threads = workers});
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> px(-30, kW + 30), py(-30, kH + 30), pz(0.0, 1.0), pc(0.0, 1.0);
  std::vector<RasterVertex> v;
  for (int i = 0; i < 600; ++i) {
    const double z = pz(rng);
    for (int k = 0; k < 3; ++k)
      v.push_back({clip_of_window(px(rng), py(rng), z, kW, kH, 0.5 + pc(rng)),
                   {static_cast<float>(pc(rng)), static_cast<float>(pc(rng)) * 1e-3f, static_cast<float>(pc(rng)) * 1e3f, 1}});
  }
  RasterRig rig(kW, kH, {Format::rgba32f, Format::rgba16f}, Format::depth32f, workers == 0 ? nullptr : &js);
  GraphicsPipelineDesc additive;
  additive.blend[0] = BlendMode::additive;
  additive.blend[1] = BlendMode::alpha;
  additive.raster.cull = CullMode::back;
  rig.draw(rig.pipeline(additive), v);
  GraphicsPipelineDesc depth;
  depth.depth = {.test = true, .write = true, .compare = CompareOp::less_equal};
  depth.blend[0] = BlendMode::additive;
  rig.draw(rig.pipeline(depth), v, {}, {0, 0, 0, 0}, 1.0f, /*load=*/true);
  std::vector<std::byte> all;
  for (const TextureHandle t : {rig.colors[0], rig.colors[1], rig.depth}) {
    auto b = rig.dev->read_texture(t);
    REQUIRE(b.ok());
    all.insert(all.end(), b->begin(), b->end());
  }
  return all;
}

}  // namespace

TEST_CASE("null rasteriser output is bit-identical for 0, 1, 2 and 3 worker threads", "[null][raster]") {
  const auto serial = render(0);
  // Not blank: the scene covers most of the screen.
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < std::size_t{kW} * kH * 16; i += 16) {
    float r;
    std::memcpy(&r, serial.data() + i, 4);
    nonzero += r != 0.0f;
  }
  CHECK(nonzero > std::size_t{kW} * kH / 2);
  for (const std::uint32_t workers : {1u, 2u, 3u}) {
    INFO("workers " << workers);
    CHECK(render(workers) == serial);
  }
  CHECK(render(0) == serial);  // and run to run
}

// A whole Renderer frame on the null device has pixels: the core passes' CPU twins rasterise the pavilion deterministically.
#include <catch2/catch.hpp>
#include <cmath>
#include <string_view>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/pavilion.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 160, kH = 90;

// The second frame's output (top row first, RGBA8) of the clear-air core frame: G-buffer, lighting, tone map.
std::vector<std::uint8_t> render_pavilion(std::uint32_t workers) {
  jobs::JobSystem jobs({.worker_threads = workers});
  auto device = rhi::create_null_device({.jobs = workers == 0 ? nullptr : &jobs, .record_trace = false});
  scene::SceneData s = scene::build_pavilion(1);
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  auto renderer = render::Renderer::create(*device, jobs, gpu, {.width = kW, .height = kH});
  REQUIRE(renderer.ok());
  render::FrameView view;
  for (std::uint64_t f = 0; f < 2; ++f) {
    REQUIRE(render::update_world_transforms(registry).ok());
    REQUIRE(render::extract_frame(registry, {inst->camera, kW, kH, f, 0.0}, view).ok());
    const Status st = (*renderer)->render(registry, view);
    INFO((st.ok() ? std::string() : st.error().message));
    REQUIRE(st.ok());
  }
  auto px = (*renderer)->read_output_rgba8();
  REQUIRE(px.ok());
  return *px;
}

std::uint64_t hash_of(const std::vector<std::uint8_t>& px) {
  return rhi::fnv1a64(std::string_view(reinterpret_cast<const char*>(px.data()), px.size()));
}

}  // namespace

TEST_CASE("a null-device frame of the pavilion has an image: lit geometry, black sky, not flat", "[null]") {
  const auto px = render_pavilion(0);
  REQUIRE(px.size() == std::size_t{kW} * kH * 4);
  // Rec. 709 luma in [0, 1]. A blank or constant frame has stddev 0; the pavilion's lantern-lit
  // floor, roof and columns against the black night give about 0.055 at this size.
  double sum = 0, sum2 = 0;
  std::size_t lit = 0, opaque = 0;
  for (std::size_t i = 0; i < px.size(); i += 4) {
    const double y = (0.2126 * px[i] + 0.7152 * px[i + 1] + 0.0722 * px[i + 2]) / 255.0;
    sum += y;
    sum2 += y * y;
    lit += y > 0.02;
    opaque += px[i + 3] == 255;
  }
  const double n = static_cast<double>(kW) * kH;
  const double mean = sum / n, stddev = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  INFO("luma mean " << mean << " stddev " << stddev << " lit " << lit);
  CHECK(stddev > 0.03);
  CHECK(lit > std::size_t{kW} * kH / 20);  // lit geometry covers about 9% of the frame
  CHECK(lit < std::size_t{kW} * kH);       // and some of it is background
  CHECK(opaque == std::size_t{kW} * kH);   // the tone map writes alpha 1 everywhere
}

TEST_CASE("the null frame's image hash is the same on every run and for 0, 1, 2 and 4 worker threads", "[null]") {
  const std::uint64_t serial = hash_of(render_pavilion(0));
  CHECK(hash_of(render_pavilion(0)) == serial);
  for (const std::uint32_t workers : {1u, 2u, 4u}) {
    INFO("workers " << workers);
    CHECK(hash_of(render_pavilion(workers)) == serial);
  }
}

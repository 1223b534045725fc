// LightVolumesModule on the null device: its CPU twins against the double reference of the same
// shadow map, bit-identical frames for 1 and 3 threads, nothing added where nothing casts a shadow,
// parameters and bad descs.
#include <catch2/catch.hpp>
#include <cstring>

#include "brume/airlight/airlight_module.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_volumes_frame.hpp"

using namespace brume;
using namespace brume::light_volumes;

namespace {

struct Errors {
  double mean = 0.0, worst = 0.0, peak = 0.0;
  std::uint32_t worst_x = 0, worst_y = 0;
};

// Every `stride`-th pixel in x and y against the reference; relative to max(ref, 1% of the frame's peak).
Errors compare(const test::FrameResult& r, const test::FrameReference& ref, std::uint32_t stride) {
  std::vector<double> want;
  Errors e;
  for (std::uint32_t y = 0; y < test::kFrameH; y += stride)
    for (std::uint32_t x = 0; x < test::kFrameW; x += stride) {
      want.push_back(ref.la(x, y));
      e.peak = std::max(e.peak, want.back());
    }
  std::size_t k = 0;
  for (std::uint32_t y = 0; y < test::kFrameH; y += stride)
    for (std::uint32_t x = 0; x < test::kFrameW; x += stride, ++k) {
      const double got = r.inscatter[(std::size_t{y} * test::kFrameW + x) * 4];
      REQUIRE(std::isfinite(got));
      const double err = std::abs(got - want[k]) / std::max(want[k], 0.01 * e.peak);
      e.mean += err;
      if (err > e.worst) e = {e.mean, err, e.peak, x, y};
    }
  e.mean /= static_cast<double>(k);
  return e;
}

}  // namespace

TEST_CASE("Light volumes on the null device equal the double reference of the same shadow map", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  // The point's six faces and the sun's four cascades (GL runs all five cases against the
  // reference, and the point and the spot seen from inside its cone against this device).
  for (const std::size_t ci : {std::size_t{0}, std::size_t{4}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    {
      INFO(c.name);
      test::LightVolumesFrame frame(*device, jobs, c.kind);
      const test::FrameResult r = frame.render(c);
      const test::FrameReference ref(r, frame.view(), c.g);
      REQUIRE(ref.faces() > 0);
      const Errors e = compare(r, ref, 4);
      REQUIRE(e.peak > 0.0);
      INFO("mean " << e.mean << ", worst " << e.worst << " at (" << e.worst_x << ", " << e.worst_y << ")");
      WARN(c.name << ": null vs reference, mean " << e.mean << ", worst " << e.worst << " at (" << e.worst_x << ", "
                  << e.worst_y << "), faces " << r.faces);
      CHECK(e.mean <= 5e-3);
    }
  }
}

TEST_CASE("An unshadowed spot light's in-scatter is its cone's interval of each ray (null device)", "[null]") {
  // No shadow map: one full-screen draw, F(clamp(d, lo, hi)) - F(lo); the reference in double over
  // the same interval (spot_cone_interval, point_inscatter). The eye outside the cone (lo > 0 on
  // the rays that meet it) and inside (lo = 0).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  for (const std::size_t ci : {std::size_t{2}, std::size_t{3}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    INFO(c.name);
    test::LightVolumesFrame frame(*device, jobs, c.kind, {.shadowed = false});
    const test::FrameResult r = frame.render(c);
    CHECK(r.faces == 1);
    const test::FrameReference ref(r, frame.view(), c.g);
    double peak = 0.0, mean = 0.0, worst = 0.0;
    std::vector<double> want;
    for (std::uint32_t y = 0; y < test::kFrameH; y += 4)
      for (std::uint32_t x = 0; x < test::kFrameW; x += 4) {
        want.push_back(ref.unshadowed_spot_la(x, y, frame.view()));
        peak = std::max(peak, want.back());
      }
    REQUIRE(peak > 0.0);
    std::size_t k = 0;
    for (std::uint32_t y = 0; y < test::kFrameH; y += 4)
      for (std::uint32_t x = 0; x < test::kFrameW; x += 4, ++k) {
        const double got = r.inscatter[(std::size_t{y} * test::kFrameW + x) * 4];
        const double e = std::abs(got - want[k]) / std::max(want[k], 0.01 * peak);
        mean += e;
        worst = std::max(worst, e);
      }
    mean /= static_cast<double>(k);
    WARN(c.name << ", unshadowed: null vs reference, mean " << mean << ", worst " << worst);
    CHECK(mean <= 5e-3);
  }
}

TEST_CASE("Light-volume frames on the null device are bit-identical for 1 and 3 threads", "[null]") {
  // The spot seen from inside its cone: its face and its eye term; every kernel runs per screen tile.
  for (const std::size_t ci : {std::size_t{3}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    std::vector<float> frames[2];
    int k = 0;
    for (std::uint32_t workers : {0u, 2u}) {
      jobs::JobSystem jobs({.worker_threads = workers});
      auto device = rhi::create_null_device({.jobs = &jobs});
      test::LightVolumesFrame frame(*device, jobs, c.kind);
      frames[k++] = frame.render(c).inscatter;
    }
    INFO(c.name);
    REQUIRE(frames[0].size() == frames[1].size());
    CHECK(std::memcmp(frames[0].data(), frames[1].data(), frames[0].size() * sizeof(float)) == 0);
  }
}

TEST_CASE("Without a shadow map the module adds no pass and leaves the frame as it was", "[null]") {
  // Beside the airlight, as in the sandbox (a media-stage module changes how the core lights
  // surfaces in fog, so the frame without any such module is another frame).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const test::FrameCase& c = test::kFrameCases[0];
  test::LightVolumesFrame with(*device, jobs, c.kind, {.shadowed = false, .airlight = true});
  test::LightVolumesFrame without(*device, jobs, c.kind, {.shadowed = false, .light_volumes = false, .airlight = true});
  with.draw(c);
  without.draw(c);
  const graph::FrameGraph& g = with.renderer().graph();
  for (std::uint32_t i = 0; i < g.pass_count(); ++i) CHECK(g.pass(i).name.rfind("light-volumes", 0) != 0);
  CHECK(g.pass_count() == without.renderer().graph().pass_count());
  CHECK(g.blackboard().find<LightVolumesInscatter>() == nullptr);
  const auto a = with.scene_color(), b = without.scene_color();
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

TEST_CASE("With light volumes the airlight leaves the shadowed light out of La: no light is counted twice", "[null]") {
  // The sky (T = 0 through the medium): SceneColor is in-scatter alone. Airlight alone puts the
  // lamp's unshadowed La there; with light volumes after it, SceneColor is exactly their target.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const test::FrameCase& c = test::kFrameCases[0];
  test::LightVolumesFrame both(*device, jobs, c.kind, {.airlight = true});
  test::LightVolumesFrame airlight(*device, jobs, c.kind, {.light_volumes = false, .airlight = true});
  const test::FrameResult r = both.render(c);
  const auto color = both.scene_color();
  airlight.draw(c);
  const auto alone = airlight.scene_color();
  int sky = 0;
  for (std::size_t p = 0; p < r.depth.size(); ++p) {
    if (r.depth[p] < 1.0f) continue;
    ++sky;
    CHECK(color[p * 4] == r.inscatter[p * 4]);
    CHECK(alone[p * 4] > 0.0f);
  }
  CHECK(sky > 100);
}

TEST_CASE("Light-volume parameters and descs: ranges checked, errors name the field", "[null]") {
  LightVolumesModule m;
  CHECK(m.parameter_value("light-volumes.enabled") == "true");
  REQUIRE(m.set_parameter("light-volumes.mesh_step", "4").ok());
  CHECK(m.desc().mesh_step == 4);
  CHECK_FALSE(m.set_parameter("light-volumes.mesh_step", "17").ok());
  CHECK_FALSE(m.set_parameter("light-volumes.mesh_step", "-1").ok());
  REQUIRE(m.set_parameter("light-volumes.mesh_step", "0").ok());
  CHECK(mesh_step_for(0, 64) == 1);
  CHECK(mesh_step_for(0, 129) == 1);
  CHECK(mesh_step_for(0, 130) == 2);
  CHECK(mesh_step_for(0, 1024) == 8);
  CHECK(mesh_step_for(0, 4096) == 32);
  CHECK(mesh_step_for(3, 1024) == 3);
  REQUIRE(m.set_parameter("light-volumes.enabled", "false").ok());
  CHECK_FALSE(m.desc().enabled);
  const auto bad = m.set_parameter("light-volumes.nope", "1");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().code == static_cast<int>(LightVolumesErrc::unknown_parameter));
  CHECK(bad.error().message.find("light-volumes.nope") != std::string::npos);

  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  scene::SceneData s = test::frame_scene(test::LightKind::point);
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  auto r = render::Renderer::create(*device, jobs, gpu, {.width = 32, .height = 18});
  REQUIRE(r.ok());
  const auto st = (*r)->add_module(std::make_unique<LightVolumesModule>(LightVolumesModuleDesc{.mesh_step = -1}));
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().message.find("mesh_step") != std::string::npos);
}

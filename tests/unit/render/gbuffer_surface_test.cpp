// The G-buffer's surface id: every drawn pixel names its surface (opaque, or which translucent
// material), sky pixels are 0, and the pixel's id agrees with the geometry seen through it.
#include <catch2/catch.hpp>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "surface_id_scene.hpp"

using namespace brume;

TEST_CASE("surface ids round-trip through their thresholds for the whole translucent range", "[render]") {
  CHECK_FALSE(render::is_surface(render::kSurfaceIdSky));
  CHECK(render::is_surface(render::kSurfaceIdOpaque));
  CHECK(render::translucent_index_of(render::kSurfaceIdOpaque) == -1);
  CHECK(render::translucent_index_of(render::kSurfaceIdSky) == -1);
  for (std::uint32_t i = 0; i < render::kMaxTranslucentMaterials; ++i) {
    const float id = render::translucent_surface_id(i);
    // The id must survive an rgba16f round trip (integers are exact to 2048).
    const float stored = rhi::half_to_float(rhi::float_to_half(id));
    REQUIRE(stored == id);
    REQUIRE(render::is_surface(stored));
    REQUIRE(render::translucent_index_of(stored) == static_cast<int>(i));
  }
}

TEST_CASE("the G-buffer marks sky, opaque floor and each translucent material where they are seen", "[null]") {
  const scene::SceneData s = test::surface_id_scene();
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = nullptr, .record_trace = false});
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  REQUIRE(gpu.translucent_materials().size() == 2);
  CHECK(gpu.translucent_materials()[1].scene_material == 2);
  CHECK(gpu.translucent_materials()[1].params.sigma_a_per_m == glm::vec3(1.0f));
  CHECK(gpu.meshes()[1].bounds_min_m.y == Approx(0.0f).margin(1e-6));
  CHECK(gpu.meshes()[1].bounds_max_m.y == Approx(2.0f).margin(1e-6));
  gpu.release(*device);

  const test::SurfaceIdCounts c = test::check_surface_ids(test::render_light_frame(*device, jobs, s));
  CHECK(c.sky > 100);
  CHECK(c.floor > 100);
  CHECK(c.sphere > 100);
}

// The core lighting through the whole frame on GL: light upload, the compute tile cull and the
// lighting pass, against the direct per-pixel sum over every light and against the null device.
#include <catch2/catch.hpp>

#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_frame.hpp"
#include "surface_id_scene.hpp"

using namespace brume;

TEST_CASE("a GL frame with 256 point + 32 spot lights equals the per-pixel sum over every light", "[gl]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  const scene::SceneData s = test::many_lights_scene(21);
  const test::LightFrameImages f = test::render_light_frame(**device, jobs, s, {1e-12f, 1e-12f});
  const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
  double peak = 0.0;
  std::vector<glm::dvec3> ref(std::size_t{w} * h, glm::dvec3(0.0));
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t i = std::size_t{y} * w + x;
      if (f.normal[4 * i + 3] < 0.5f) continue;
      ref[i] = test::pixel_reference(f, x, y);
      peak = std::max(peak, std::max(ref[i].x, std::max(ref[i].y, ref[i].z)));
    }
  REQUIRE(peak > 0.0);
  // Budget as on the null device (rgba16f storage, float arithmetic, 7e-4 measured there) plus the
  // driver's freedom in pow, inversesqrt and exp (a few ulp, amplified 30x by pow(cos_r, 30)) and
  // llvmpipe's rounding of 16F stores toward zero (one more binary16 step): 3e-3 relative, pixels
  // under 0.1% of the peak held to 0.1% of the peak.
  double worst = 0.0;
  std::size_t pixels = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (f.normal[4 * i + 3] < 0.5f) continue;
    ++pixels;
    for (std::size_t ch = 0; ch < 3; ++ch)
      worst = std::max(worst, std::abs(f.color[4 * i + ch] - ref[i][static_cast<int>(ch)]) /
                                  std::max(ref[i][static_cast<int>(ch)], 1e-3 * peak));
  }
  INFO("worst relative " << worst << " over " << pixels << " pixels");
  REQUIRE(pixels > 8000);
  CHECK(worst < 3e-3);
  WARN("256 point + 32 spot lights, GL frame vs direct sum: worst relative " << worst);

  // The same frame on the null device (the passes' CPU twins): the images agree pixel by pixel.
  jobs::JobSystem null_jobs({.worker_threads = 0});
  auto null_device = rhi::create_null_device({.jobs = nullptr, .record_trace = false});
  const test::LightFrameImages n = test::render_light_frame(*null_device, null_jobs, s, {1e-12f, 1e-12f});
  double worst_null = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i)
    for (std::size_t ch = 0; ch < 3; ++ch)
      worst_null = std::max(worst_null, std::abs(double(f.color[4 * i + ch]) - double(n.color[4 * i + ch])) /
                                            std::max(double(n.color[4 * i + ch]), 1e-3 * peak));
  INFO("GL vs null worst relative " << worst_null);
  CHECK(worst_null < 3e-3);
  WARN("GL vs null frame: worst relative " << worst_null);
}

TEST_CASE("GL: the sky where nothing was drawn and a sun at 30 degrees on the floor, as on the null device", "[gl]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  scene::SceneData s = test::light_floor_scene(30.0f, {0.0, 3.0, 8.0}, {0.0, 2.0, -10.0});
  s.sky = scene::Sky{{0.02f, 0.05f, 0.3f}, {0.2f, 0.1f, 0.05f}};
  test::add_light(s, scene::DirectionalLight{glm::vec3(50.0f), 0.0f, {}}, {0.0f, 5.0f, 0.0f}, {0.866, -0.5, 0.0});
  test::add_light(s, scene::SpotLight{glm::vec3(20.0f), 6.0f, 0.3f, 0.5f, {}}, {1.0f, 3.0f, -3.0f});
  const test::LightFrameImages g = test::render_light_frame(**device, jobs, s);
  jobs::JobSystem null_jobs({.worker_threads = 0});
  auto null_device = rhi::create_null_device({.jobs = nullptr, .record_trace = false});
  const test::LightFrameImages n = test::render_light_frame(*null_device, null_jobs, s);
  int sky = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < g.color.size() / 4; ++i) {
    sky += g.normal[4 * i + 3] < 0.5f;
    for (std::size_t ch = 0; ch < 3; ++ch)
      worst = std::max(worst, std::abs(double(g.color[4 * i + ch]) - double(n.color[4 * i + ch])) /
                                  std::max(double(n.color[4 * i + ch]), 1e-2));
  }
  REQUIRE(sky > 1000);
  INFO("GL vs null worst relative " << worst);
  // acos/sqrt of the sky ambient and the sky's view direction: a few ulp, plus one binary16 step.
  CHECK(worst < 3e-3);
}

TEST_CASE("GL: the G-buffer's surface ids mark sky, opaque floor and the translucent sphere's material", "[gl]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  const test::SurfaceIdCounts c = test::check_surface_ids(test::render_light_frame(**device, jobs, test::surface_id_scene()));
  CHECK(c.sky > 100);
  CHECK(c.floor > 100);
  CHECK(c.sphere > 100);
}

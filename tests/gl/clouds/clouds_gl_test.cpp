// clouds-gather on GL: the GLSL voxel walk against the null device's CPU twin (gather_ray in
// double) over the whole frame, 160 x 90, for a soft cloud under sun and sky, a thin one, an
// opaque one in front of an emissive wall, and a wall in front of the cloud; with the module's
// defaults, so the low-density segments are on (clouds_low_density_gl_test.cpp checks that they
// matter).
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "clouds_module_test_frame.hpp"

using namespace brume;

TEST_CASE("clouds-gather on GL matches the null device's CPU gather pixel by pixel", "[gl][clouds]") {
  // Budget: the GLSL marches in float what the CPU marches in double: the voxel walk's crossing
  // points (float ray parameters ~50 m, 4e-6 m), e^{-kappa dt} and the running transmittance over
  // ~30 segments x 4 pieces, the trilinear weights: 1e-3. Plus the SceneColor the pass composes
  // over: the core's scene-lighting on GL and its CPU twin round the same sky to rgba16f one ulp
  // apart at some pixels (2^-10 relative; measured 9.76e-4 on sky pixels beside the cloud). At
  // 2e-3 relative, or 1e-3 of the frame's peak for dim pixels.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  struct Case {
    const char* name;
    test::CloudFrameSpec spec;
  };
  test::CloudFrameSpec soft;
  test::CloudFrameSpec thin;
  thin.shape = test::CloudShape::uniform;
  thin.extinction_per_m = 0.002f;
  test::CloudFrameSpec opaque;
  opaque.shape = test::CloudShape::uniform;
  opaque.extinction_per_m = 0.5f;
  opaque.back_wall = true;
  opaque.back_wall_emission = 5.0f;
  test::CloudFrameSpec wall;
  wall.front_wall = true;
  wall.g = 0.5f;
  const Case cases[] = {{"soft cloud, sun and sky, g 0.85", soft},
                        {"thin uniform cloud", thin},
                        {"opaque cloud before an emissive wall", opaque},
                        {"a wall in front, g 0.5", wall}};
  for (const Case& c : cases) {
    SECTION(c.name) {
      test::CloudFrame a_frame(**gl, jobs, c.spec);
      test::CloudFrame b_frame(*null, jobs, c.spec);
      const std::vector<float> a = a_frame.render_baked();
      const std::vector<float> b = b_frame.render_baked();
      REQUIRE(a.size() == b.size());
      double peak = 0.0, worst = 0.0, cloud_peak = 0.0;
      std::size_t worst_at = 0;
      for (float v : b) peak = std::max(peak, static_cast<double>(v));
      REQUIRE(peak > 0.0);
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;
        REQUIRE(std::isfinite(a[i]));
        const double e = std::abs(static_cast<double>(a[i]) - b[i]) / std::max(static_cast<double>(b[i]), 1e-3 * peak);
        if (e > worst) {
          worst = e;
          worst_at = i / 4;
        }
        cloud_peak = std::max(cloud_peak, static_cast<double>(b[i]));
      }
      INFO("worst relative difference GL vs null " << worst << " at pixel (" << worst_at % test::kCloudW << ", "
                                                   << worst_at / test::kCloudW << ")");
      CHECK(worst < 2e-3);
      WARN(c.name << ": GL vs null, worst relative " << worst);
    }
  }
}

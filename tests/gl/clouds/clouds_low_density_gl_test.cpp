// clouds-gather's low-density segments on GL (the GLSL run walk, the cube field's 3-D texture, the
// closed Poisson sum per SH band) against the null device's CPU twin, on frames where the
// segments change the image by far more than the tolerance, and the uniform-sky furnace on GL.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "clouds_module_test_frame.hpp"

using namespace brume;

namespace {

clouds::CloudsModuleDesc with_segments(bool on) {
  clouds::CloudsModuleDesc d;
  d.low_density = on;
  return d;
}

}  // namespace

TEST_CASE("clouds-gather's low-density segments on GL match the null device's", "[gl][clouds]") {
  // Budget as in clouds_gl_test.cpp (float march against double, 2e-3 relative or 1e-3 of the
  // peak), plus the field's coefficients filtered by the texture unit instead of in double.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  test::CloudFrameSpec soft;  // dense core, thin rims
  test::CloudFrameSpec furnace;
  furnace.shape = test::CloudShape::uniform;
  furnace.extinction_per_m = 0.032f;  // voxel optical depth 0.08: all thin
  furnace.albedo = 1.0f;
  furnace.sun_irradiance = glm::vec3(0.0f);
  furnace.sky_zenith = furnace.sky_horizon = glm::vec3(1.0f);
  struct Case {
    const char* name;
    test::CloudFrameSpec spec;
  };
  const Case cases[] = {{"soft cloud, sun and sky", soft}, {"thin conservative cloud in a uniform sky", furnace}};
  for (const Case& c : cases) {
    SECTION(c.name) {
      test::CloudFrame g_on(**gl, jobs, c.spec, true, with_segments(true));
      test::CloudFrame n_on(*null, jobs, c.spec, true, with_segments(true));
      test::CloudFrame n_off(*null, jobs, c.spec, true, with_segments(false));
      const std::vector<float> a = g_on.render_baked();
      const std::vector<float> b = n_on.render_baked();
      const std::vector<float> o = n_off.render_baked();
      REQUIRE(a.size() == b.size());
      double peak = 0.0, worst = 0.0, effect = 0.0, furnace_worst = 0.0;
      for (float v : b) peak = std::max(peak, static_cast<double>(v));
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;
        REQUIRE(std::isfinite(a[i]));
        const double scale = std::max(static_cast<double>(b[i]), 1e-3 * peak);
        worst = std::max(worst, std::abs(static_cast<double>(a[i]) - b[i]) / scale);
        effect = std::max(effect, std::abs(static_cast<double>(o[i]) - b[i]) / scale);
        furnace_worst = std::max(furnace_worst, std::abs(1.0 - static_cast<double>(a[i])));
      }
      std::printf("low density on GL, %s: GL vs null worst relative %.3e; the segments change the null frame by up to %.3e%s\n",
                  c.name, worst, effect,
                  c.spec.albedo == 1.0f ? (", GL furnace worst |L - 1| " + std::to_string(furnace_worst)).c_str() : "");
      CHECK(worst < 2e-3);
      CHECK(effect > 20.0 * worst);
      // The null path's furnace bound (clouds_low_density_frame_test.cpp), on GL.
      if (c.spec.albedo == 1.0f) CHECK(furnace_worst < 0.07);
    }
  }
}

// The cube light box in the frame on the null device: the irradiance pass's sky term on the floor
// under a Sky, against cube_box_irradiance (box on) and the sky's closed form (box off); the panel's
// cube-light-box switch.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/sky.hpp"
#include "brume/translucent_brdf/brdf_sss_terms.hpp"
#include "brume/translucent_brdf/cube_light_box.hpp"
#include "translucent_brdf_module_test_frame.hpp"

using namespace brume;
using translucent_brdf::DebugView;

TEST_CASE("Under a Sky the floor's irradiance carries the cube light box, or the sky's closed form when it is off", "[translucent_brdf]") {
  // E_t / pi on the floor (normal +y) under the overhead sun and a zenith/horizon sky:
  // (Ft(1) E_sun + Ft(1) E_sky(+y)) / pi, E_sky = sum_f L_f P_f(+y) with the box on (the top face
  // and the side faces' upper halves), (2pi/3)(zenith - horizon) + pi horizon with it off.
  // Budget: the kernel's float (acos of the clipped corners): 1e-5.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::overhead_sun);
  const scene::Sky sky{{0.3f, 0.4f, 0.9f}, {0.2f, 0.15f, 0.1f}};
  f.registry().emplace<scene::Sky>(f.registry().create(), sky);
  const glm::dvec3 zenith(sky.zenith_radiance_w_per_m2_sr), horizon(sky.horizon_radiance_w_per_m2_sr);
  const glm::dvec3 sun(2.0, 1.5, 1.0);
  const double ft = translucent_brdf::fresnel_transmittance(test::tbrdf_floor_medium().ior, 1.0);
  const glm::dvec3 up(0.0, 1.0, 0.0);
  const glm::dvec3 box = translucent_brdf::cube_box_irradiance(translucent_brdf::cube_box_sky_radiance(zenith, horizon), up);
  const glm::dvec3 exact = translucent_brdf::sky_irradiance_exact(zenith, horizon, up);
  REQUIRE(std::abs(box.z - exact.z) > 0.05 * exact.z);  // the two differ enough to tell apart
  for (const bool on : {true, false}) {
    DYNAMIC_SECTION("cube-light-box " << on) {
      REQUIRE(f.module().set_parameter("translucent-brdf.cube-light-box", on ? "true" : "false").ok());
      REQUIRE(f.module().set_parameter("translucent-brdf.debug_view", "irradiance").ok());
      const std::vector<float> irr = f.render();
      const glm::dvec3 expect = (sun * ft + (on ? box : exact) * ft) / 3.14159265358979323846;
      double worst = 0.0;
      int n = 0;
      for (std::uint32_t y = 0; y < f.height(); ++y)
        for (std::uint32_t x = 0; x < f.width(); ++x) {
          if (!f.floor_hit(x + 0.5, y + 0.5)) continue;
          ++n;
          const std::size_t i = (std::size_t{y} * f.width() + x) * 4;
          for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(irr[i + c] - expect[c]) / expect[c]);
        }
      REQUIRE(n > 3000);
      CHECK(worst < 1e-5);
    }
  }
}

TEST_CASE("translucent-brdf.cube-light-box is a boolean on the panel, on by default", "[translucent_brdf]") {
  translucent_brdf::TranslucentBrdfModule m;
  CHECK(m.parameter_value("translucent-brdf.cube-light-box") == "true");
  CHECK(m.set_parameter("translucent-brdf.cube-light-box", "false").ok());
  CHECK(!m.settings().cube_light_box);
  const auto st = m.set_parameter("translucent-brdf.cube-light-box", "maybe");
  REQUIRE(!st.ok());
  CHECK(st.error().message.find("cube-light-box") != std::string::npos);
  CHECK(!m.settings().cube_light_box);
}

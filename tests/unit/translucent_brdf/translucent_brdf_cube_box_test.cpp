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

TEST_CASE("Under a Sky the floor's Lss with the box is Lss of the faces as directional lights", "[translucent_brdf]") {
  // The single-scattering pass lights with each face of the box as a directional light from F / |F|
  // of irradiance L_f |F| (cube_face_vector at the floor's normal +y): the same frame with those five
  // lights (the -y face is below the floor) in place of the Sky has the same Lss, up to the float
  // of the two routes to each light's direction and irradiance. Budget 1e-4 relative.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const scene::Sky sky{{0.3f, 0.4f, 0.9f}, {0.2f, 0.15f, 0.1f}};
  test::TbrdfFrame with_sky(*device, jobs, test::TbrdfLight::overhead_sun);
  with_sky.registry().emplace<scene::Sky>(with_sky.registry().create(), sky);
  scene::SceneData lit = test::tbrdf_floor_scene(test::TbrdfLight::overhead_sun);
  const auto faces = translucent_brdf::cube_box_sky_radiance(glm::dvec3(sky.zenith_radiance_w_per_m2_sr),
                                                             glm::dvec3(sky.horizon_radiance_w_per_m2_sr));
  int added = 0;
  for (int f = 0; f < translucent_brdf::kCubeFaces; ++f) {
    const glm::dvec3 v = translucent_brdf::cube_face_vector(f, {0.0, 1.0, 0.0});
    if (glm::length(v) == 0.0) continue;
    ++added;
    const glm::dvec3 travel = -glm::normalize(v);
    const glm::dvec3 from(0.0, 0.0, -1.0);  // a light's travel direction in its node's frame
    const glm::dquat q = glm::normalize(glm::dquat(1.0 + glm::dot(from, travel), glm::cross(from, travel)));
    lit.lights.push_back({"face", scene::DirectionalLight{glm::vec3(faces[static_cast<std::size_t>(f)] * glm::length(v)), 0.0f, {}}});
    scene::Node node;
    node.name = "face";
    node.light = static_cast<std::int32_t>(lit.lights.size() - 1);
    node.local.rotation = glm::quat(q);
    lit.nodes.push_back(node);
  }
  REQUIRE(added == 5);
  test::TbrdfFrame with_lights(*device, jobs, std::move(lit), test::TbrdfFrame::kEye, test::TbrdfFrame::kTarget);
  for (test::TbrdfFrame* fr : {&with_sky, &with_lights})
    REQUIRE(fr->module().set_parameter("translucent-brdf.debug_view", "single").ok());
  const std::vector<float> a = with_sky.render();
  const std::vector<float> b = with_lights.render();
  REQUIRE(a.size() == b.size());
  // Floor pixels only: elsewhere the single view passes SceneColor through, the Sky in one frame.
  double worst = 0.0;
  int n = 0;
  for (std::uint32_t y = 0; y < with_sky.height(); ++y)
    for (std::uint32_t x = 0; x < with_sky.width(); ++x) {
      if (!with_sky.floor_hit(x + 0.5, y + 0.5)) continue;
      ++n;
      const std::size_t i = (std::size_t{y} * with_sky.width() + x) * 4;
      for (std::size_t c = 0; c < 3; ++c) {
        REQUIRE(b[i + c] > 0.0f);
        worst = std::max(worst, std::abs(static_cast<double>(a[i + c]) - b[i + c]) / b[i + c]);
      }
    }
  REQUIRE(n > 3000);
  WARN("Lss, box vs its faces as directional lights: worst relative " << worst);
  CHECK(worst < 1e-4);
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

// The translucent-brdf passes on GL against the same frame on the null device (the passes' CPU
// twins), every pixel of the 160x90 floor frame, each term's debug view and the composed frame,
// under a sun, a lamp, and a lamp whose shadow map (an opaque card's shadow) the passes sample.
#include <catch2/catch.hpp>

#include <cmath>

#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/sky.hpp"
#include "translucent_brdf_module_test_frame.hpp"

using namespace brume;
using translucent_brdf::DebugView;

TEST_CASE("translucent-brdf on GL matches the null device pixel by pixel", "[gl]") {
  // Budget per pixel: the drivers' exp/sqrt/pow and the rasterisers' depth32f (the rebuilt points and
  // so every distance of the gathers): measured <= 2.6e-4 for Lss and Lsm, 9.2e-4 for the composed
  // frame (the core's rgba16f SceneColor); and a gather sample that lands across a texel edge on one
  // device fetches the next texel's irradiance: measured 7.3e-3 at one pixel of the lamp-lit Lsm.
  // Worst 1e-2 relative (or 1% of the view's peak for dim pixels), mean over the frame 1e-3. With the
  // shadowed lamp the two devices' shadow maps are rasterised differently (the core's shadow tests
  // allow mismatches within 3 texels of an edge): there, under 1% of the values beyond 1e-2.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  for (const test::TbrdfLight light :
       {test::TbrdfLight::overhead_sun, test::TbrdfLight::low_point, test::TbrdfLight::shadowed_lamp}) {
    test::TbrdfFrame gl_frame(**gl, jobs, light);
    test::TbrdfFrame null_frame(*null, jobs, light);
    for (const DebugView v : {DebugView::irradiance, DebugView::single, DebugView::multiple, DebugView::full}) {
      const char* light_name = light == test::TbrdfLight::overhead_sun ? "sun"
                               : light == test::TbrdfLight::low_point ? "lamp"
                                                                      : "shadowed lamp";
      DYNAMIC_SECTION(light_name << ", view " << static_cast<int>(v)) {
        for (test::TbrdfFrame* f : {&gl_frame, &null_frame}) {
          translucent_brdf::TranslucentBrdfSettings s = f->module().settings();
          s.view = v;
          REQUIRE(f->module().set_settings(s).ok());
        }
        const std::vector<float> a = gl_frame.render();
        const std::vector<float> b = null_frame.render();
        REQUIRE(a.size() == b.size());
        double peak = 0.0;
        for (float x : b) peak = std::max(peak, static_cast<double>(x));
        REQUIRE(peak > 0.0);
        double worst = 0.0, sum = 0.0;
        std::size_t worst_at = 0, n = 0, over = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
          if (i % 4 == 3) continue;
          REQUIRE(std::isfinite(a[i]));
          const double e = std::abs(static_cast<double>(a[i]) - b[i]) / std::max(static_cast<double>(b[i]), 0.01 * peak);
          sum += e;
          ++n;
          over += e > 1e-2 ? 1 : 0;
          if (e > worst) {
            worst = e;
            worst_at = i / 4;
          }
        }
        INFO("worst relative GL vs null " << worst << " at pixel (" << worst_at % test::kTbrdfW << ", "
                                          << worst_at / test::kTbrdfW << "), mean " << sum / static_cast<double>(n));
        INFO(over << " of " << n << " values beyond 1e-2");
        if (light == test::TbrdfLight::shadowed_lamp)
          CHECK(static_cast<double>(over) < 0.01 * static_cast<double>(n));
        else
          CHECK(worst < 1e-2);
        CHECK(sum / static_cast<double>(n) < 1e-3);
        WARN("GL vs null, worst " << worst << ", mean " << sum / static_cast<double>(n) << ", " << over << " of " << n
                                  << " beyond 1e-2");
      }
    }
  }
}

TEST_CASE("translucent-brdf's Lcr on GL matches the null device pixel by pixel on the back-lit slab", "[gl]") {
  // The slab of translucent_brdf_module_test_frame.hpp, 2 cm thick, lit from behind (and with the
  // card's shadow on half its back face): the thickness pass's back depth (both rasterisers draw
  // the same back faces, depth32f), the back normal rebuilt from it, the Fresnel factors and
  // e^{-sigma_t' d} in each driver's float; the thickness view, Lcr and the composed frame.
  // Worst 1e-2 relative (or 1% of the view's peak); mean 1e-3. With the card the two devices'
  // shadow maps are rasterised differently along the card's edge: there under 2% of the values
  // beyond 1e-2.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  for (const bool card : {false, true}) {
    const scene::SceneData scene = test::tbrdf_slab_scene(0.02, card);
    test::TbrdfFrame gl_frame(**gl, jobs, scene, test::kTbrdfSlabEye, glm::dvec3(0.0));
    test::TbrdfFrame null_frame(*null, jobs, scene, test::kTbrdfSlabEye, glm::dvec3(0.0));
    for (const DebugView v : {DebugView::thickness, DebugView::transmission, DebugView::full}) {
      DYNAMIC_SECTION((card ? "card" : "open") << ", view " << static_cast<int>(v)) {
        for (test::TbrdfFrame* f : {&gl_frame, &null_frame}) {
          translucent_brdf::TranslucentBrdfSettings s = f->module().settings();
          s.view = v;
          REQUIRE(f->module().set_settings(s).ok());
        }
        const std::vector<float> a = gl_frame.render();
        const std::vector<float> b = null_frame.render();
        REQUIRE(a.size() == b.size());
        double peak = 0.0;
        for (float x : b) peak = std::max(peak, static_cast<double>(x));
        REQUIRE(peak > 0.0);
        double worst = 0.0, sum = 0.0;
        std::size_t n = 0, over = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
          if (i % 4 == 3) continue;
          REQUIRE(std::isfinite(a[i]));
          const double e = std::abs(static_cast<double>(a[i]) - b[i]) / std::max(static_cast<double>(b[i]), 0.01 * peak);
          sum += e;
          ++n;
          over += e > 1e-2 ? 1 : 0;
          worst = std::max(worst, e);
        }
        INFO("worst " << worst << ", mean " << sum / static_cast<double>(n) << ", " << over << " of " << n << " beyond 1e-2");
        if (card)
          CHECK(static_cast<double>(over) < 0.02 * static_cast<double>(n));
        else
          CHECK(worst < 1e-2);
        CHECK(sum / static_cast<double>(n) < 1e-3);
        WARN("slab GL vs null, worst " << worst << ", mean " << sum / static_cast<double>(n) << ", " << over << " of " << n
                                       << " beyond 1e-2");
      }
    }
  }
}

TEST_CASE("translucent-brdf's cube light box on GL matches the null device on the floor under a Sky", "[gl]") {
  // The six faces clipped to the floor's plane and Lambert's formula in each driver's float (acos):
  // the irradiance view, Lss (the faces as lights) and the composed frame, box on and off. Worst 1e-2 relative (or 1% of
  // the view's peak), mean 1e-3, as the floor frames above.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame gl_frame(**gl, jobs, test::TbrdfLight::low_point);
  test::TbrdfFrame null_frame(*null, jobs, test::TbrdfLight::low_point);
  for (test::TbrdfFrame* f : {&gl_frame, &null_frame})
    f->registry().emplace<scene::Sky>(f->registry().create(), scene::Sky{{0.3f, 0.4f, 0.9f}, {0.2f, 0.15f, 0.1f}});
  for (const bool box : {true, false})
    for (const DebugView v : {DebugView::irradiance, DebugView::single, DebugView::full}) {
      DYNAMIC_SECTION("cube-light-box " << box << ", view " << static_cast<int>(v)) {
        for (test::TbrdfFrame* f : {&gl_frame, &null_frame}) {
          translucent_brdf::TranslucentBrdfSettings s = f->module().settings();
          s.view = v;
          s.cube_light_box = box;
          REQUIRE(f->module().set_settings(s).ok());
        }
        const std::vector<float> a = gl_frame.render();
        const std::vector<float> b = null_frame.render();
        REQUIRE(a.size() == b.size());
        double peak = 0.0;
        for (float x : b) peak = std::max(peak, static_cast<double>(x));
        REQUIRE(peak > 0.0);
        double worst = 0.0, sum = 0.0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
          if (i % 4 == 3) continue;
          REQUIRE(std::isfinite(a[i]));
          const double e = std::abs(static_cast<double>(a[i]) - b[i]) / std::max(static_cast<double>(b[i]), 0.01 * peak);
          sum += e;
          ++n;
          worst = std::max(worst, e);
        }
        CHECK(worst < 1e-2);
        CHECK(sum / static_cast<double>(n) < 1e-3);
        WARN("sky GL vs null, worst " << worst << ", mean " << sum / static_cast<double>(n));
      }
    }
}

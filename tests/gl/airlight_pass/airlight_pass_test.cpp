// airlight-resolve through the whole frame (scene -> registry -> extract -> graph -> GL) against the
// CPU: every pixel against pixel_radiance_tabulated (the tables in float: the arithmetic the shader
// is meant to do), a grid of pixels against pixel_radiance_exact (double-precision physics; its
// surface term is a hemisphere quadrature, too slow for every pixel), and every pixel against the
// same frame on the null device (the pass's CPU twin). The frame: a floor under two lights in fog,
// sky above the horizon (rays to infinity); see tests/unit/render/airlight_floor_frame.hpp.
#include <catch2/catch.hpp>

#include "airlight_floor_frame.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"

using namespace brume;

// [slow]: every case builds its own full-size tables; the sanitizer run skips it and keeps the
// smaller frames of this suite, which run the same shaders.
TEST_CASE("airlight-resolve on GL matches the CPU reference pixel by pixel", "[gl][slow]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  test::FloorFrame frame(**device, jobs);
  constexpr std::uint32_t kW = test::kFloorW, kH = test::kFloorH;
  for (const test::FloorCase& c : test::kFloorCases) {
    SECTION(c.name) {
      const std::vector<float> img = frame.render(c);
      const airlight::Medium medium = frame.medium(c);
      const auto lights = frame.lights();
      const airlight::AirlightTables tables = test::FloorFrame::tables_for(c, jobs);

      double peak = 0.0;
      std::vector<std::array<float, 3>> tab(std::size_t{kW} * kH);
      for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x) {
          tab[y * kW + x] = airlight::pixel_radiance_tabulated(frame.pixel(x, y), medium, lights, tables);
          for (float v : tab[y * kW + x]) peak = std::max(peak, static_cast<double>(v));
        }
      REQUIRE(peak > 0.0);

      // Against the float CPU path, every pixel: the composed frame (core Lp,d, + albedo Lp,a in the
      // surfaces stage, T SceneColor + albedo La in the media stage) is the reference's
      // e^{-kt d} (Lp,d + albedo Lp,a) + albedo La term for term. Budget: hardware filtering of the
      // tables (3e-4 relative, measured; modules/airlight/README.md) plus rgba16f storage: SceneColor
      // is rgba16f between the stages, rounded after scene-lighting and after the additive
      // airlight-surface (2^-11 = 4.9e-4 each), the media pass writes rgba32f. The single-pass frame
      // rounded once (bound 2e-3, measured 1.89e-3); one more rounding: 2.5e-3 (measured 1.96e-3 to
      // 2.19e-3). Pixels under 1% of the frame's peak are held to 1% of the peak in absolute terms.
      double worst_tab = 0.0;
      for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x)
          for (std::size_t ch = 0; ch < 3; ++ch) {
            const double gl = img[(std::size_t{y} * kW + x) * 4 + ch];
            REQUIRE(std::isfinite(gl));
            const double r = tab[y * kW + x][ch];
            worst_tab = std::max(worst_tab, std::abs(gl - r) / std::max(r, 0.01 * peak));
          }
      INFO("worst relative error against the tabulated CPU path " << worst_tab);
      CHECK(worst_tab < 2.5e-3);
      WARN(c.name << ": GL vs tabulated CPU, worst relative " << worst_tab);

      // Against the double-precision reference on an 8x6 grid of pixels (both sides of the horizon).
      // Budget: the tables themselves (<= 0.23% H and J, 0.73% J between Phong layers) plus the above.
      double worst = 0.0, sum = 0.0;
      std::size_t n = 0;
      for (std::uint32_t gy = 0; gy < 6; ++gy)
        for (std::uint32_t gx = 0; gx < 8; ++gx) {
          const std::uint32_t x = gx * kW / 8 + 3, y = gy * kH / 6 + 2;
          const auto ref = airlight::pixel_radiance_exact(frame.pixel(x, y), medium, lights);
          for (std::size_t ch = 0; ch < 3; ++ch) {
            const double e = std::abs(img[(std::size_t{y} * kW + x) * 4 + ch] - ref[ch]) / std::max(ref[ch], 0.01 * peak);
            sum += e;
            ++n;
            worst = std::max(worst, e);
          }
        }
      INFO("worst relative error " << worst << ", mean " << sum / static_cast<double>(n));
      CHECK(worst < 0.01);
      CHECK(sum / static_cast<double>(n) < 0.003);
    }
  }
}

TEST_CASE("The fogged frame on GL and on the null device agree pixel by pixel", "[gl]") {
  // Both render the same scene through the same Renderer; GL runs the GLSL, the null device the
  // passes' CPU twins. Budget per pixel: GL's hardware table filtering (3e-4), the two rasterisers'
  // depth (the null one's window depth of this 600 m floor is off the plane's by up to 4e-4 of
  // d_vp, measured, 3.4e-3 of the radiance near the Phong highlight) and one rgba16f step (4.9e-4)
  // on each side: 5e-3 relative, or 1% of the frame's peak for dim pixels.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  test::FloorFrame gl_frame(**gl, jobs, 0, false, test::kSmallTables);
  test::FloorFrame null_frame(*null, jobs, 0, false, test::kSmallTables);
  for (const test::FloorCase& c : test::kFloorCases) {
    SECTION(c.name) {
      const std::vector<float> a = gl_frame.render(c);
      const std::vector<float> b = null_frame.render(c);
      REQUIRE(a.size() == b.size());
      double peak = 0.0;
      for (float v : b) peak = std::max(peak, static_cast<double>(v));
      REQUIRE(peak > 0.0);
      double worst = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;  // alpha: 1 on both
        REQUIRE(std::isfinite(a[i]));
        worst = std::max(worst, std::abs(static_cast<double>(a[i]) - b[i]) / std::max(static_cast<double>(b[i]), 0.01 * peak));
      }
      INFO("worst relative difference GL vs null " << worst);
      CHECK(worst < 5e-3);
      WARN(c.name << ": GL vs null, worst relative " << worst);
    }
  }
}

TEST_CASE("On GL too, every point light of the frame reaches the airlight, beyond the 16 a uniform block held", "[gl]") {
  // 26 point lights (the shaders walk SceneLights' light buffer): the frame equals
  // pixel_radiance_tabulated over all 26. Budget 6e-3: the 2-light case's 2.5e-3 plus the depth term
  // of the GL-vs-null budget below (the rasterised depth of the grazing floor, 4e-4 of d_vp, through
  // e^{-kt d_vp} and the highlights): the 24 lights added along the floor put surface light where the
  // floor is far and grazing (measured worst 4.7e-3 at pixel (42, 20), near the horizon). Dropping
  // lights 17..26 changes the frame by far more (80x at dim pixels, the null-device test).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  test::FloorFrame frame(**device, jobs, 24);
  constexpr std::uint32_t kW = test::kFloorW, kH = test::kFloorH;
  const test::FloorCase& c = test::kFloorCases[0];
  const std::vector<float> img = frame.render(c);
  const airlight::Medium medium = frame.medium(c);
  const auto lights = frame.lights();
  REQUIRE(lights.size() == 26);
  const airlight::AirlightTables tables = test::FloorFrame::tables_for(c, jobs);
  std::vector<std::array<float, 3>> tab(std::size_t{kW} * kH);
  double peak = 0.0;
  for (std::uint32_t y = 0; y < kH; ++y)
    for (std::uint32_t x = 0; x < kW; ++x) {
      tab[y * kW + x] = airlight::pixel_radiance_tabulated(frame.pixel(x, y), medium, lights, tables);
      for (float v : tab[y * kW + x]) peak = std::max(peak, static_cast<double>(v));
    }
  double worst = 0.0;
  std::size_t worst_at = 0;
  for (std::size_t i = 0; i < tab.size(); ++i)
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const double v = img[i * 4 + ch];
      REQUIRE(std::isfinite(v));
      const double e = std::abs(v - tab[i][ch]) / std::max<double>(tab[i][ch], 0.01 * peak);
      if (e > worst) {
        worst = e;
        worst_at = i;
      }
    }
  INFO("worst relative error against the tabulated CPU path over 26 lights " << worst << " at pixel ("
                                                                               << worst_at % kW << ", " << worst_at / kW
                                                                               << ") of " << kW << "x" << kH);
  CHECK(worst < 6e-3);
  WARN("26 point lights: GL vs tabulated CPU, worst relative " << worst);
}

// airlight-resolve on the null device, through the whole frame (scene -> registry -> extract ->
// graph -> null rasteriser with the passes' CPU twins): every pixel against the module's CPU
// reference pixel_radiance_tabulated() for the ray through the pixel centre, and a grid of pixels
// against pixel_radiance_exact() (double-precision physics). Deterministic across thread counts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

#include "airlight_floor_frame.hpp"
#include "brume/airlight/airlight_exact.hpp"
#include "brume/math/rng.hpp"
#include "brume/render/light_cull.hpp"
#include "brume/rhi/null/null_device.hpp"

using namespace brume;

// [slow]: every case builds its own full-size tables; the sanitizer run skips it and keeps the
// bit-identity frames, which run the same kernels.
TEST_CASE("airlight-resolve on the null device matches the CPU reference pixel by pixel", "[null][slow]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::FloorFrame frame(*device, jobs);
  constexpr std::uint32_t kW = test::kFloorW, kH = test::kFloorH;
  for (const test::FloorCase& c : test::kFloorCases) {
    SECTION(c.name) {
      const std::vector<float> img = frame.render(c);
      const airlight::Medium medium = frame.medium(c);
      const auto lights = frame.lights();
      const airlight::AirlightTables tables = test::FloorFrame::tables_for(c, jobs);

      double peak = 0.0;
      std::vector<std::array<float, 3>> tab(std::size_t{kW} * kH);
      std::size_t hits = 0;
      for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x) {
          const airlight::PixelInput px = frame.pixel(x, y);
          hits += px.hit ? 1 : 0;
          tab[y * kW + x] = airlight::pixel_radiance_tabulated(px, medium, lights, tables);
          for (float v : tab[y * kW + x]) peak = std::max(peak, static_cast<double>(v));
        }
      REQUIRE(peak > 0.0);
      REQUIRE(hits > kW * kH / 4);       // floor and sky both in view
      REQUIRE(hits < kW * kH * 3 / 4);

      // The kernel runs the same function; what differs is the frame's plumbing: the view ray and
      // d_vp rebuilt in float from the rasterised depth32f G-buffer, and the rgba16f result (4.9e-4).
      // The rasterised window depth of this 600 m floor is off the plane's by up to ~3e-6 (measured:
      // 0.9936125 for 0.9936153 at pixel (36, 14)), 4e-4 of d_vp; near the Phong highlight that is
      // about 3e-3 of the radiance (measured 2.7e-3 to 3.4e-3). Pixels under 1% of the peak are held to 1% of it.
      double worst = 0.0;
      std::size_t worst_at = 0;
      for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x)
          for (std::size_t ch = 0; ch < 3; ++ch) {
            const double v = img[(std::size_t{y} * kW + x) * 4 + ch];
            REQUIRE(std::isfinite(v));
            const double r = tab[y * kW + x][ch];
            const double e = std::abs(v - r) / std::max(r, 0.01 * peak);
            if (e > worst) {
              worst = e;
              worst_at = y * kW + x;
            }
          }
      INFO("worst relative error against the tabulated CPU path " << worst << " at pixel (" << worst_at % kW << ", "
                                                                   << worst_at / kW << ")");
      CHECK(worst < 5e-3);
      WARN(c.name << ": null vs tabulated CPU, worst relative " << worst);

      // Against the double-precision reference on an 8x6 grid: the tables' own error (<= 0.23% for
      // H and J, 0.73% for J between Phong layers) plus the above, as on GL.
      double worst_exact = 0.0, sum = 0.0;
      std::size_t n = 0;
      for (std::uint32_t gy = 0; gy < 6; ++gy)
        for (std::uint32_t gx = 0; gx < 8; ++gx) {
          const std::uint32_t x = gx * kW / 8 + 3, y = gy * kH / 6 + 2;
          const auto ref = airlight::pixel_radiance_exact(frame.pixel(x, y), medium, lights);
          for (std::size_t ch = 0; ch < 3; ++ch) {
            const double e = std::abs(img[(std::size_t{y} * kW + x) * 4 + ch] - ref[ch]) / std::max(ref[ch], 0.01 * peak);
            worst_exact = std::max(worst_exact, e);
            sum += e;
            ++n;
          }
        }
      INFO("worst relative error against the exact reference " << worst_exact << ", mean " << sum / static_cast<double>(n));
      CHECK(worst_exact < 0.01);
      WARN(c.name << ": null vs exact CPU, worst " << worst_exact << ", mean " << sum / static_cast<double>(n));
      CHECK(sum / static_cast<double>(n) < 0.003);
    }
  }
}

TEST_CASE("The fogged null frame is bit-identical for 0, 1 and 3 worker threads", "[null]") {
  std::vector<std::vector<float>> frames;
  for (std::uint32_t threads : {0u, 1u, 3u}) {
    jobs::JobSystem jobs({.worker_threads = threads});
    auto device = rhi::create_null_device({.jobs = &jobs});
    test::FloorFrame frame(*device, jobs, 0, false, test::kSmallTables);
    frames.push_back(frame.render(test::kFloorCases[1]));
  }
  CHECK(frames[0] == frames[1]);
  CHECK(frames[0] == frames[2]);
}

TEST_CASE("Every point light of the frame reaches the airlight, beyond the 16 a uniform block held", "[null]") {
  // 26 point lights: the airlight passes walk SceneLights' light buffer. The frame must equal
  // pixel_radiance_tabulated summed over all 26: the budget above plus more of its depth term, since
  // the 24 lights added along the floor light it where it is far and grazing (6e-3; measured 4.8e-3).
  // The first 16 alone leave out ten lights' La and Lp,a: 80x at dim pixels.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::FloorFrame frame(*device, jobs, 24);
  constexpr std::uint32_t kW = test::kFloorW, kH = test::kFloorH;
  const test::FloorCase& c = test::kFloorCases[0];
  const std::vector<float> img = frame.render(c);
  const airlight::Medium medium = frame.medium(c);
  const auto lights = frame.lights();
  REQUIRE(lights.size() == 26);
  const airlight::AirlightTables tables = test::FloorFrame::tables_for(c, jobs);
  std::vector<std::array<float, 3>> all(std::size_t{kW} * kH), first16(std::size_t{kW} * kH);
  double peak = 0.0;
  for (std::uint32_t y = 0; y < kH; ++y)
    for (std::uint32_t x = 0; x < kW; ++x) {
      const airlight::PixelInput px = frame.pixel(x, y);
      all[y * kW + x] = airlight::pixel_radiance_tabulated(px, medium, lights, tables);
      first16[y * kW + x] = airlight::pixel_radiance_tabulated(
          px, medium, std::span<const airlight::PointLightSample>(lights.data(), 16), tables);
      for (float v : all[y * kW + x]) peak = std::max(peak, static_cast<double>(v));
    }
  double worst = 0.0, worst16 = 0.0;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const double v = img[i * 4 + ch];
      worst = std::max(worst, std::abs(v - all[i][ch]) / std::max<double>(all[i][ch], 0.01 * peak));
      worst16 = std::max(worst16, std::abs(v - first16[i][ch]) / std::max<double>(first16[i][ch], 0.01 * peak));
    }
  INFO("worst against all 26 lights " << worst << ", against the first 16 " << worst16);
  CHECK(worst < 6e-3);
  CHECK(worst16 > 0.02);  // the test can tell a frame that dropped lights
  WARN("26 point lights: null vs tabulated CPU, worst relative " << worst << " (first 16 only: " << worst16 << ")");
}

TEST_CASE("Lights beyond the core's media cull radius add at most the stated cutoff of in-scatter each", "[null]") {
  // render::medium_cull_radius_m bounds a light's in-scattered radiance along any view ray segment
  // that stays at least that far from it: sigma_s p_max I pi e^{-kt D} / h <= cutoff. Checked here
  // against the exact airlight (airlight_exact, double) over random media (g of both signs, coloured
  // kt and albedo), lights and rays (finite and infinite): every light the radius would cut adds at
  // most `cutoff` per channel, so a pixel loses at most (lights cut) x cutoff against the uncut sum,
  // which is what the airlight passes evaluate (they walk every point light, no tile list).
  brume::math::Rng rng(77);
  std::size_t cut = 0, kept = 0;
  double worst_ratio = 0.0;
  for (int i = 0; i < 3000; ++i) {
    scene::ParticipatingMedium m;
    m.extinction_per_m = {static_cast<float>(std::exp(rng.uniform(std::log(1e-3), std::log(0.5)))),
                          static_cast<float>(std::exp(rng.uniform(std::log(1e-3), std::log(0.5)))),
                          static_cast<float>(std::exp(rng.uniform(std::log(1e-3), std::log(0.5))))};
    m.albedo = {static_cast<float>(rng.uniform(0.2, 1.0)), static_cast<float>(rng.uniform(0.2, 1.0)), 1.0f};
    m.g = static_cast<float>(rng.uniform(-0.9, 0.9));
    const glm::dvec3 light(rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(-60, 60));
    const glm::vec3 intensity(static_cast<float>(rng.uniform(0.1, 50.0)), static_cast<float>(rng.uniform(0.1, 50.0)),
                              static_cast<float>(rng.uniform(0.1, 50.0)));
    const glm::dvec3 dir = glm::normalize(glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    const double length = rng.uniform() < 0.3 ? std::numeric_limits<double>::infinity() : rng.uniform(0.5, 60.0);
    // The core's default (1e-5) and larger ones, so that both sides of the radius are sampled.
    const auto cutoff = static_cast<float>(std::exp(rng.uniform(std::log(1e-5), std::log(1e-1))));
    const double dsv = glm::length(light);
    const double r = render::medium_cull_radius_m(intensity, static_cast<float>(dsv), m, cutoff);
    // Distance from the light to the ray segment [0, length] from the eye at the origin.
    const double t_closest = std::clamp(glm::dot(light, dir), 0.0, length);
    const double h_seg = glm::length(light - t_closest * dir);
    if (h_seg < r) {
      ++kept;
      continue;
    }
    ++cut;
    for (int c = 0; c < 3; ++c) {
      airlight::AirlightRay ray;
      ray.dsv = dsv;
      ray.gamma = std::acos(std::clamp(glm::dot(dir, light / dsv), -1.0, 1.0));
      ray.kt = m.extinction_per_m[c];
      ray.length = length;
      ray.intensity = intensity[c];
      const double la = m.albedo[c] * airlight::airlight_exact(ray, {airlight::PhaseMode::kExact, m.g, 0});
      INFO("kt " << ray.kt << " g " << m.g << " dsv " << dsv << " h_seg " << h_seg << " r " << r << " La " << la);
      CHECK(la <= static_cast<double>(cutoff) * (1.0 + 1e-4));
      worst_ratio = std::max(worst_ratio, la / cutoff);
    }
  }
  CHECK(cut > 300);  // the sampler reaches the cut side often
  CHECK(kept > 300);
  WARN("media cull: " << cut << " lights cut, " << kept << " kept; largest cut in-scatter " << worst_ratio
                      << " x the cutoff");
}

TEST_CASE("The sky is a surface at infinite distance: through the medium only La remains there", "[null]") {
  // The core draws the Sky's radiance where nothing was drawn; airlight-resolve attenuates it by
  // T = e^{-kt * inf} = 0 (kt > 0 in every channel), so sky pixels are exactly the frame without a
  // Sky (La to infinity), while floor pixels change (the Sky's ambient term lights the floor).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::FloorFrame plain(*device, jobs);
  test::FloorFrame with_sky(*device, jobs, 0, true);
  const test::FloorCase& c = test::kFloorCases[1];
  const std::vector<float> a = plain.render(c);
  const std::vector<float> b = with_sky.render(c);
  REQUIRE(a.size() == b.size());
  std::size_t sky = 0, floor_changed = 0;
  for (std::uint32_t y = 0; y < test::kFloorH; ++y)
    for (std::uint32_t x = 0; x < test::kFloorW; ++x) {
      const std::size_t i = (std::size_t{y} * test::kFloorW + x) * 4;
      if (!plain.pixel(x, y).hit) {
        ++sky;
        for (std::size_t ch = 0; ch < 3; ++ch) CHECK(b[i + ch] == a[i + ch]);
      } else if (b[i] > a[i] * 1.001f) {
        ++floor_changed;
      }
    }
  CHECK(sky > test::kFloorW * test::kFloorH / 4);
  CHECK(floor_changed > test::kFloorW * test::kFloorH / 4);
}

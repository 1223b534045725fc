// The in-scatter cull of airlight-resolve (inscatter_cull.hpp): the radius bounds what a left-out
// light adds to a view ray (against the exact airlight), a frame with many lights loses at most
// (lights left out) x cutoff per pixel against the uncut sum, and the degenerate geometries.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <vector>

#include "brume/airlight/airlight_exact.hpp"
#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/inscatter_cull.hpp"
#include "brume/math/rng.hpp"

using namespace brume::airlight;
using brume::math::DVec3;

namespace {

double log_uniform(brume::math::Rng& rng, double lo, double hi) { return std::exp(rng.uniform(std::log(lo), std::log(hi))); }

bool kept(glm::vec3 light, glm::vec3 intensity, glm::vec3 dir, float d_vp, glm::vec3 kt, glm::vec3 albedo, float scale) {
  return ray_segment_distance_m(light, dir, d_vp) <= inscatter_cull_radius_m(intensity, glm::length(light), kt, albedo, scale);
}

}  // namespace

TEST_CASE("A light beyond its in-scatter cull radius adds at most the cutoff to the view ray (exact airlight)", "[null]") {
  // Random media (coloured kt and albedo, g of both signs), lights, rays finite and infinite, and
  // cutoffs 1e-5..1e-1 W/(m^2 sr): every light the radius leaves out must scatter at most the cutoff
  // into the segment in each channel, by airlight_exact (double, exact HG: the bound's own model).
  brume::math::Rng rng(2026);
  std::size_t cut = 0, in = 0;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 kt(static_cast<float>(log_uniform(rng, 1e-3, 0.5)), static_cast<float>(log_uniform(rng, 1e-3, 0.5)),
                       static_cast<float>(log_uniform(rng, 1e-3, 0.5)));
    const glm::vec3 albedo(static_cast<float>(rng.uniform(0.2, 1.0)), static_cast<float>(rng.uniform(0.2, 1.0)), 1.0f);
    const auto g = static_cast<float>(rng.uniform(-0.9, 0.9));
    const glm::vec3 light(static_cast<float>(rng.uniform(-40, 40)), static_cast<float>(rng.uniform(-40, 40)),
                          static_cast<float>(rng.uniform(-40, 40)));
    const glm::vec3 intensity(static_cast<float>(log_uniform(rng, 1e-3, 50.0)), static_cast<float>(log_uniform(rng, 1e-3, 50.0)),
                              static_cast<float>(log_uniform(rng, 1e-3, 50.0)));
    const glm::vec3 dir = glm::normalize(glm::vec3(static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1)),
                                                   static_cast<float>(rng.uniform(-1, 1))));
    const float d_vp = rng.uniform() < 0.3 ? -1.0f : static_cast<float>(rng.uniform(0.5, 60.0));
    const auto cutoff = static_cast<float>(log_uniform(rng, 1e-5, 1e-1));
    if (kept(light, intensity, dir, d_vp, kt, albedo, inscatter_cull_scale(g, cutoff))) {
      ++in;
      continue;
    }
    ++cut;
    const double dsv = glm::length(light);
    for (int c = 0; c < 3; ++c) {
      AirlightRay ray;
      ray.dsv = dsv;
      ray.gamma = std::acos(std::clamp(static_cast<double>(glm::dot(dir, light)) / dsv, -1.0, 1.0));
      ray.kt = kt[c];
      ray.length = d_vp < 0.0f ? std::numeric_limits<double>::infinity() : static_cast<double>(d_vp);
      ray.intensity = intensity[c];
      const double la = albedo[c] * airlight_exact(ray, {PhaseMode::kExact, g, 0});
      INFO("kt " << ray.kt << " g " << g << " dsv " << dsv << " d_vp " << d_vp << " La " << la << " cutoff " << cutoff);
      CHECK(la <= static_cast<double>(cutoff) * (1.0 + 1e-4));
      worst = std::max(worst, la / static_cast<double>(cutoff));
    }
  }
  CHECK(cut > 300);  // both sides of the radius are sampled
  CHECK(in > 300);
  CHECK(worst > 0.01);  // the cut side reaches near the bound, not only empty space
  WARN("in-scatter cull: " << cut << " cut, " << in << " kept; largest cut La " << worst << " x the cutoff");
}

TEST_CASE("A frame with many lights loses at most (lights left out) x cutoff per pixel against the uncut sum", "[null]") {
  // 48x27 view rays over a floor (finite rays) and sky (infinite), 150 point lights of 5 mW/sr to
  // 0.5 W/sr in a 40 m box: pixel_inscatter_tabulated (the float path airlight_resolve_kernel runs)
  // over the lights the cull keeps against all of them. Each left-out light adds La >= 0 below the
  // cutoff, so 0 <= all - kept <= n_cut x cutoff per channel (the tables' 0.5% on top of the bound).
  AirlightTablesDesc td;
  td.h_size_a = 64;
  td.h_size_b = 128;
  td.j_size_a = 8;
  td.j_size_b = 8;
  td.j_layers = 1;
  td.legendre = false;
  td.exact = true;
  td.exact_g = 0.6;
  const AirlightTables tables = build_airlight_tables(td);
  Medium m;
  m.kt = {0.03, 0.04, 0.05};
  m.albedo = {0.9, 0.85, 0.8};
  m.phase = {PhaseMode::kExact, 0.6, 0};
  const glm::vec3 kt(0.03f, 0.04f, 0.05f), albedo(0.9f, 0.85f, 0.8f);
  brume::math::Rng rng(12);
  std::vector<PointLightSample> lights;
  std::vector<glm::vec3> pos, inten;
  for (int i = 0; i < 150; ++i) {
    pos.emplace_back(rng.uniform(-20, 20), rng.uniform(0.5, 6.0), rng.uniform(-40, -2));
    inten.emplace_back(log_uniform(rng, 5e-3, 0.5), log_uniform(rng, 5e-3, 0.5), log_uniform(rng, 5e-3, 0.5));
    lights.push_back({DVec3(pos.back()), {inten.back().x, inten.back().y, inten.back().z}});
  }
  constexpr int kW = 48, kH = 27;
  for (float cutoff : {1e-5f, 1e-4f, 1e-3f}) {
    INFO("cutoff " << cutoff);
    const float scale = inscatter_cull_scale(0.6f, cutoff);
    std::size_t cut_total = 0;
    double worst_ratio = 0.0, worst_abs = 0.0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const glm::vec3 dir = glm::normalize(glm::vec3((static_cast<float>(x) + 0.5f) / kW * 2.0f - 1.0f,
                                                       ((static_cast<float>(y) + 0.5f) / kH * 2.0f - 1.0f) * 0.5625f, -1.0f));
        PixelInput px;
        px.view_dir = DVec3(dir);
        px.hit = dir.y < -0.02f;  // the floor 1.5 m below the eye
        const float d_vp = px.hit ? 1.5f / -dir.y : -1.0f;
        px.depth = px.hit ? d_vp : 0.0;
        std::vector<PointLightSample> keep;
        for (std::size_t i = 0; i < lights.size(); ++i)
          if (kept(pos[i], inten[i], dir, d_vp, kt, albedo, scale)) keep.push_back(lights[i]);
        const std::size_t n_cut = lights.size() - keep.size();
        cut_total += n_cut;
        const auto all = pixel_inscatter_tabulated(px, m, lights, tables);
        const auto part = pixel_inscatter_tabulated(px, m, keep, tables);
        for (std::size_t c = 0; c < 3; ++c) {
          const double lost = static_cast<double>(all[c]) - static_cast<double>(part[c]);
          const double bound = static_cast<double>(n_cut) * cutoff * 1.005;
          INFO("pixel " << x << ", " << y << " channel " << c << " cut " << n_cut << " lost " << lost);
          CHECK(lost >= -1e-6 * static_cast<double>(all[c]));
          CHECK(lost <= bound + 1e-6 * static_cast<double>(all[c]));
          if (n_cut > 0) worst_ratio = std::max(worst_ratio, lost / (static_cast<double>(n_cut) * cutoff));
          worst_abs = std::max(worst_abs, lost);
        }
      }
    // The cull leaves lights out (the test is not of an uncut frame) and what it loses is measurable.
    CHECK(cut_total > std::size_t{kW} * kH);  // more than one light per pixel on average
    CHECK(worst_abs > 0.0);
    WARN("cutoff " << cutoff << ": " << static_cast<double>(cut_total) / (kW * kH) << " of 150 lights cut per pixel, "
                   << "largest loss " << worst_abs << " (" << worst_ratio << " x lights cut x cutoff)");
  }
}

TEST_CASE("In-scatter cull: degenerate rays and lights", "[null]") {
  const glm::vec3 dir(0.0f, 0.0f, -1.0f);
  // A light on the ray, or at the eye: distance 0, kept at any cutoff.
  CHECK(ray_segment_distance_m({0.0f, 0.0f, -5.0f}, dir, 10.0f) == 0.0f);
  CHECK(ray_segment_distance_m({0.0f, 0.0f, 0.0f}, dir, -1.0f) == 0.0f);
  // Behind the eye the nearest point is the eye; past a finite ray's end it is the end.
  CHECK(ray_segment_distance_m({0.0f, 3.0f, 4.0f}, dir, 10.0f) == Approx(5.0f));
  CHECK(ray_segment_distance_m({0.0f, 3.0f, -14.0f}, dir, 10.0f) == Approx(5.0f));
  // The sky (d_vp < 0) runs on: the perpendicular foot far along the ray.
  CHECK(ray_segment_distance_m({0.0f, 3.0f, -1000.0f}, dir, -1.0f) == Approx(3.0f));
  // A zero-length ray (a surface at the eye) is the eye itself.
  CHECK(ray_segment_distance_m({0.0f, 3.0f, -4.0f}, dir, 0.0f) == Approx(5.0f));
  // No medium in a channel (kt = 0) scatters nothing there: radius 0 when every channel is clear.
  CHECK(inscatter_cull_radius_m({1.0f, 1.0f, 1.0f}, 5.0f, glm::vec3(0.0f), glm::vec3(1.0f), 1e4f) == 0.0f);
  // A dark light has radius 0; the brightest channel sets the radius.
  CHECK(inscatter_cull_radius_m(glm::vec3(0.0f), 5.0f, glm::vec3(0.1f), glm::vec3(1.0f), 1e4f) == 0.0f);
  const float r = inscatter_cull_radius_m({0.0f, 2.0f, 0.0f}, 0.0f, glm::vec3(0.1f), glm::vec3(0.5f), 1.0f);
  CHECK(r == Approx(0.1f));
  // The closed form of the radius at g = 0: p_max = 1 / (4 pi), so rho = albedo kt I e^{-kt D} / (4 cutoff).
  CHECK(inscatter_cull_scale(0.0f, 1e-3f) == Approx(250.0f));
  // |g| -> 1 grows p_max without bound, both signs alike.
  CHECK(inscatter_cull_scale(0.99f, 1e-3f) == Approx(inscatter_cull_scale(-0.99f, 1e-3f)));
  CHECK(inscatter_cull_scale(0.99f, 1e-3f) > 1e4f * inscatter_cull_scale(0.0f, 1e-3f));
}

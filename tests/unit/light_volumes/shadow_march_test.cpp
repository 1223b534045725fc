// The brute-force march against the same shadow face: its mesh reading equals the mesh, its texel reading is within a texel, and La converges.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "brume/light_volumes/light_volume_mesh.hpp"
#include "brume/light_volumes/shadow_march.hpp"
#include "brume/math/rng.hpp"
#include "light_volumes_test_support.hpp"

using namespace brume::light_volumes;
using namespace brume::light_volumes::test;

namespace {

constexpr std::uint32_t kRes = 48;

struct Scene {
  glm::mat4 vp;
  glm::dvec3 light, forward;
  ShadowFace face;
  LightVolumeMesh mesh;
};

// A spot face with a dozen random occluding rectangles at 2..9 m (nearest wins), window depths as
// the shadow pass stores them (planes perpendicular to the axis: one depth per rectangle).
Scene random_scene(std::uint64_t seed) {
  Scene s;
  const glm::vec3 pos(0.0f, 3.0f, 0.0f), dir(0.05f, -1.0f, 0.1f);
  s.vp = spot_view_proj(pos, dir, 0.7f, 0.05f, 14.0f);
  s.light = glm::dvec3(pos);
  s.forward = glm::normalize(glm::dvec3(dir));
  brume::math::Rng rng(seed);
  std::vector<float> depth(kRes * kRes, 1.0f);
  for (int q = 0; q < 12; ++q) {
    const auto x0 = static_cast<std::uint32_t>(rng.uniform(0.0, kRes - 4.0)), y0 = static_cast<std::uint32_t>(rng.uniform(0.0, kRes - 4.0));
    const auto w = static_cast<std::uint32_t>(rng.uniform(2.0, 14.0)), h = static_cast<std::uint32_t>(rng.uniform(2.0, 14.0));
    const float z = static_cast<float>(window_depth(s.vp, s.light + rng.uniform(2.0, 9.0) * s.forward));
    for (std::uint32_t y = y0; y < std::min(kRes, y0 + h); ++y)
      for (std::uint32_t x = x0; x < std::min(kRes, x0 + w); ++x) depth[y * kRes + x] = std::min(depth[y * kRes + x], z);
  }
  auto f = make_shadow_face(s.vp, kRes, depth, false, s.light, "scene");
  REQUIRE(f.ok());
  s.face = std::move(*f);
  s.mesh = build_light_volume_mesh(s.face);
  return s;
}

// A view ray crossing the light's cone sideways, below the light.
PointLightRay crossing_ray(brume::math::Rng& rng, const Scene& s) {
  PointLightRay r;
  r.eye = s.light + glm::dvec3(rng.uniform(-9.0, -6.0), rng.uniform(-8.0, -1.0), rng.uniform(-3.0, 3.0));
  const glm::dvec3 target = s.light + s.forward * rng.uniform(3.0, 10.0) + glm::dvec3(0.0, 0.0, rng.uniform(-1.0, 1.0));
  r.dir = glm::normalize(target - r.eye);
  r.light = s.light;
  r.kt = 0.15;
  r.intensity = 10.0;
  return r;
}

bool inside(const std::vector<LitInterval>& lit, double x) {
  for (const LitInterval& l : lit)
    if (x >= l.a && x <= l.b) return true;
  return false;
}

double distance_to_ends(const std::vector<LitInterval>& lit, double x) {
  double d = 1e300;
  for (const LitInterval& l : lit) d = std::min({d, std::abs(x - l.a), std::abs(x - l.b)});
  return d;
}

}  // namespace

TEST_CASE("The march's mesh reading (interpolated depth) agrees with the ray-mesh intersection at every point", "[null]") {
  // Two codes for one set: triangles hit by Möller–Trumbore vs the depth surface interpolated over
  // the same triangles in window coordinates. Points within 1e-6 m of an interval end are skipped.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Scene s = random_scene(seed);
    brume::math::Rng rng(seed + 100);
    int lit_points = 0, dark_points = 0;
    for (int i = 0; i < 40; ++i) {
      const PointLightRay r = crossing_ray(rng, s);
      const auto lit = lit_intervals(s.mesh, r.eye, r.dir);
      for (int k = 0; k < 3000; ++k) {
        const double x = 25.0 * (k + 0.5) / 3000.0;
        if (distance_to_ends(lit, x) < 1e-6) continue;
        const bool a = inside(lit, x), b = face_lit(s.face, r.eye + x * r.dir, ShadowReading::kMesh);
        if (a != b) FAIL("seed " << seed << " ray " << i << " x " << x << ": mesh " << a << " march " << b);
        (a ? lit_points : dark_points) += 1;
      }
    }
    CHECK(lit_points > 10000);
    CHECK(dark_points > 10000);
  }
}

TEST_CASE("The lit part of a ray agrees with the nearest-texel map to within a texel's footprint on the ray", "[null]") {
  // The mesh's edge runs from one texel centre to the next; the map's lies on the texel border
  // between them. Every point where they disagree lies within one texel (in the map's u or v) of a
  // border where the depth changes, so each run of disagreement spans at most the ray's length per
  // 2 texels of its slower coordinate: 2 / min(|du/dx|, |dv/dx|) (u, v in texels), plus the sampling step.
  const Scene s = random_scene(9);
  brume::math::Rng rng(99);
  constexpr int kSamples = 40000;
  const double len = 25.0, dx = len / kSamples;
  int runs = 0;
  double total_lit = 0.0, total_diff = 0.0;
  for (int i = 0; i < 30; ++i) {
    const PointLightRay r = crossing_ray(rng, s);
    int run_start = -1;
    for (int k = 0; k <= kSamples; ++k) {
      const double x = (k + 0.5) * dx;
      const glm::dvec3 p = r.eye + x * r.dir;
      const bool differ = k < kSamples && face_lit(s.face, p, ShadowReading::kMesh) != face_lit(s.face, p, ShadowReading::kTexel);
      if (k < kSamples && face_lit(s.face, p, ShadowReading::kTexel)) total_lit += dx;
      if (differ) total_diff += dx;
      if (differ && run_start < 0) run_start = k;
      if (!differ && run_start >= 0) {
        const double mid = 0.5 * (run_start + k) * dx;
        const glm::dvec4 c0 = face_coordinates(s.face, r.eye + (mid - 1e-4) * r.dir);
        const glm::dvec4 c1 = face_coordinates(s.face, r.eye + (mid + 1e-4) * r.dir);
        const double rate = std::min(std::abs(c1.x - c0.x), std::abs(c1.y - c0.y)) / 2e-4;  // texels per m
        const double run = (k - run_start) * dx;
        INFO("ray " << i << " run at " << mid << " m: " << run << " m, bound " << 2.0 / rate);
        CHECK(run <= 2.0 / rate + 2.0 * dx);
        ++runs;
        run_start = -1;
      }
    }
  }
  INFO(runs << " runs, mismatch " << total_diff << " m of " << total_lit << " m lit (" << total_diff / total_lit << ")");
  CHECK(runs > 20);  // the rays do cross shadow edges
  // A sanity bound on the sum (the runs above are the real check): 48 texels over the cone put a
  // texel at ~3% of its width; measured 4.5% of the lit length over 119 edge crossings.
  CHECK(total_diff < 0.1 * total_lit);
}

TEST_CASE("Light-volume La equals the march's limit: error falls as 1/N (midpoint rule over jumps)", "[null]") {
  // The march with the mesh reading integrates the same lit set; its midpoint sum has an O(Δx)
  // error from each interval end (the integrand jumps there) and O(Δx²) elsewhere, so the error
  // is at most (2 n_intervals) Δx f_max + O(Δx²): that bound is checked at every N, and the
  // observed order from N = 256 to 65536 must be about 1 (0.7 .. 1.6 over the 256x span).
  const Scene s = random_scene(4);
  brume::math::Rng rng(44);
  for (double g : {0.0, 0.5, 0.9}) {
    int rays = 0;
    double log_ratio_sum = 0.0;
    while (rays < 6) {
      const PointLightRay r = crossing_ray(rng, s);
      const double len = 25.0;
      const auto lit = lit_intervals(s.mesh, r.eye, r.dir, len);
      if (lit.size() < 2) continue;
      const double exact = point_inscatter(r, exact_hg(g), lit);
      double f_max = 0.0;
      for (int k = 0; k < 20000; ++k) f_max = std::max(f_max, point_integrand(r, exact_hg(g), len * (k + 0.5) / 20000.0));
      double err_first = 0.0, err_last = 0.0;
      for (int n : {256, 1024, 4096, 16384, 65536}) {
        const double march = march_point_inscatter(r, exact_hg(g), s.face, ShadowReading::kMesh, len, n);
        const double err = std::abs(march - exact);
        const double dxn = len / n;
        INFO("g " << g << " N " << n << " La " << exact << " march " << march);
        CHECK(err <= 2.0 * static_cast<double>(lit.size()) * dxn * f_max + 1e-3 * exact * (256.0 / n) * (256.0 / n));
        if (n == 256) err_first = err;
        if (n == 65536) err_last = err;
      }
      log_ratio_sum += std::log(err_first / std::max(err_last, 1e-300)) / std::log(256.0);
      ++rays;
    }
    // The mean observed order over the rays (one ray can hit a lucky cancellation at one N).
    const double order = log_ratio_sum / rays;
    INFO("g " << g << " observed order " << order);
    CHECK(order > 0.7);
    CHECK(order < 1.6);
  }
}

TEST_CASE("Directional: the march with the mesh reading converges to the closed form over the mesh's intervals", "[null]") {
  const glm::vec3 centre(0.0f, 12.0f, 0.0f), travel(0.15f, -1.0f, 0.05f);
  const glm::mat4 vp = ortho_view_proj(centre, travel, 6.0f, 0.0f, 24.0f);
  std::vector<float> depth(kRes * kRes, 1.0f);
  for (std::uint32_t y = 10; y < 30; ++y)
    for (std::uint32_t x = 14; x < 22; ++x) depth[y * kRes + x] = 0.4f;  // a beam 9.6 m below the cap
  auto f = make_shadow_face(vp, kRes, depth, true, glm::dvec3(centre), "sun");
  REQUIRE(f.ok());
  const LightVolumeMesh mesh = build_light_volume_mesh(*f);
  DirectionalLightRay r;
  r.travel = glm::normalize(glm::dvec3(travel));
  // Aimed through the beam's shadow 7 m below it (the texel grid only places the ray), across the light.
  const glm::dvec3 target = texel_world(*f, 18.0, 20.0, 0.7);
  r.dir = glm::normalize(glm::cross(r.travel, glm::dvec3(0.3, 0.1, 1.0)));
  r.eye = target - 8.0 * r.dir;
  r.entry = glm::dvec3(centre);
  r.kt = 0.1;
  r.irradiance = 3.0;
  const double len = 16.0;
  const auto lit = lit_intervals(mesh, r.eye, r.dir, len);
  REQUIRE(lit.size() == 2);  // lit, the beam's shadow, lit
  for (double g : {0.0, 0.9}) {
    const double exact = directional_inscatter(r, exact_hg(g), lit);
    const double coarse = std::abs(march_directional_inscatter(r, exact_hg(g), *f, ShadowReading::kMesh, len, 500) - exact);
    const double fine = std::abs(march_directional_inscatter(r, exact_hg(g), *f, ShadowReading::kMesh, len, 128000) - exact);
    INFO("g " << g << " La " << exact << " errors " << coarse << " " << fine);
    CHECK(fine <= 4.0 * (len / 128000) * exact / (lit[0].b - lit[0].a));  // 4 jumps of at most f_max Δx, f_max ~ La / lit length
    CHECK(fine < coarse);
  }
}

// The gather's low-density segments (Max et al. 2004, the border correction): the convolutions
// against the weights of cloud_low_density.hpp, the segments' optical depth against the chord,
// continuity of the radiance as the density crosses the thin band, the pixel hierarchy against
// per-pixel evaluation, thread-count independence and bad settings.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/cloud_low_density.hpp"
#include "brume/jobs/job_system.hpp"

using namespace brume::clouds;

namespace {

CloudMedium uniform_box(double kappa) {
  CloudMedium m;
  m.size = {8, 6, 8};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.assign(m.voxel_count(), static_cast<float>(kappa));
  m.albedo = 0.99;
  m.g = 0.85;
  return m;
}

// A soft ball (kappa falling from the centre to 0 at radius 6 voxels): thin rims, a dense core.
CloudMedium soft_ball() {
  CloudMedium m;
  m.size = {14, 12, 14};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.resize(m.voxel_count());
  const glm::dvec3 c = 0.5 * m.extent_m();
  for (std::uint32_t z = 0; z < m.size[2]; ++z)
    for (std::uint32_t y = 0; y < m.size[1]; ++y)
      for (std::uint32_t x = 0; x < m.size[0]; ++x) {
        const double r = glm::length(m.voxel_centre_m(x, y, z) - c) / 6.0;
        m.extinction[m.index(x, y, z)] = static_cast<float>(r < 1.0 ? 1.5 * (1.0 - r * r) : 0.0);
      }
  m.albedo = 0.99;
  m.g = 0.85;
  return m;
}

CloudLighting sun_and_sky() {
  CloudLighting l;
  l.sun_travel = glm::normalize(glm::dvec3(0.3, -0.6, -0.74));
  l.sun_irradiance = 1.0;
  l.sky_zenith = 0.05;
  l.sky_horizon = 0.1;
  return l;
}

CloudBake baked(const CloudMedium& m, const CloudLighting& l, double empty_optical_depth) {
  CloudBakeSettings b;
  b.empty_optical_depth = empty_optical_depth;
  auto r = bake_cloud(m, l, b);
  REQUIRE(r.ok());
  return std::move(r.value());
}

CloudCamera camera_on(const CloudMedium& m, std::uint32_t w, std::uint32_t h) {
  CloudCamera c;
  const glm::dvec3 centre = m.origin_m + 0.5 * m.extent_m();
  c.position_m = {centre.x, centre.y, m.extent_m().z + 12.0};
  c.forward = {0.0, 0.0, -1.0};
  c.vertical_fov_rad = 0.9;
  c.width = w;
  c.height = h;
  return c;
}

// One ray's radiance with its segments' sources evaluated exactly (no hierarchy).
double ray_radiance(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake, const glm::dvec3& o,
                    const glm::dvec3& d, const GatherSettings& s) {
  const GatherFields f = gather_fields(m, l, bake);
  std::vector<SegmentSource> sources;
  for (const LowDensitySegment& seg : low_density_segments(m, o, d, 1e12, s)) {
    auto c = segment_convolutions(f, l, seg, d, s);
    REQUIRE(c.ok());
    sources.push_back({segment_source(f, seg, d, *c), 0.0, 0.0});
  }
  return gather_ray(f, o, d, 1e12, s, sources).radiance[0];
}

}  // namespace

TEST_CASE("Low density: the convolutions weighted by q_i a^i are the segment weights applied to the cube", "[null]") {
  // Two paths to sum_i q_i a^i sum_j L_j int_bin p_{g^i}: per order (what the hierarchy stores)
  // and per bin (low_density_weights); a cube with a different radiance in every bin.
  ViewingCube cube;
  for (std::size_t j = 0; j < kDirectionBins; ++j) cube.radiance[j] = 0.1 + 0.9 * std::fabs(std::sin(0.37 * double(j) + 0.2));
  const glm::dvec3 w = glm::normalize(glm::dvec3(0.2, -0.5, 0.84));
  for (const double D : {1e-4, 0.05, 0.5, 2.0, 6.0})
    for (const double g : {-0.5, 0.0, 0.85, 0.95}) {
      auto weights = low_density_weights(D, 0.9, g, w);
      REQUIRE(weights.ok());
      const std::size_t orders = low_density_orders(D);
      CHECK(orders == weights->orders);
      auto conv = convolved_cube(cube, g, w, orders, LowDensitySettings{}.subcells);
      REQUIRE(conv.ok());
      auto q = poisson_weights(D, orders);
      REQUIRE(q.ok());
      double sum = 0.0, ai = 1.0;
      for (std::size_t i = 1; i <= orders; ++i) sum += (*q)[i] * (ai *= 0.9) * (*conv)[i - 1];
      CHECK(sum == Approx(apply_weights(*weights, cube)).epsilon(1e-12));
    }
  CHECK(low_density_orders(0.0) == 0);
  CHECK_FALSE(convolved_cube(cube, 1.0, w, 3, 12).ok());
  CHECK_FALSE(convolved_cube(cube, 0.5, 2.0 * w, 3, 12).ok());
  CHECK_FALSE(convolved_cube(cube, 0.5, w, 3, 0).ok());
}

TEST_CASE("Low density: segments are the runs of thin voxels, their optical depth the chord's, centre at half of it", "[null]") {
  // A box of 8 voxels along z with kappa 0.1 (thin) except voxels 3 and 4 (dense): along the
  // z axis two segments of 3 voxels each, D = 0.3, centres in the middle of each run.
  CloudMedium m;
  m.size = {1, 1, 8};
  m.extinction = {0.1f, 0.1f, 0.1f, 2.0f, 2.0f, 0.1f, 0.1f, 0.1f};
  GatherSettings s;
  s.low_density = true;
  const glm::dvec3 o(0.5, 0.5, 10.0), d(0.0, 0.0, -1.0);
  const auto segs = low_density_segments(m, o, d, 1e12, s);
  REQUIRE(segs.size() == 2);
  CHECK(segs[0].optical_depth == Approx(0.3).epsilon(1e-6));
  CHECK(segs[0].centre.z == Approx(6.5).epsilon(1e-6));
  CHECK(segs[1].centre.z == Approx(1.5).epsilon(1e-6));
  CHECK(segs[0].t0 == Approx(2.0));
  CHECK(segs[0].t1 == Approx(5.0));
  // Stopped inside the first run: one segment, D of the part crossed.
  const auto part = low_density_segments(m, o, d, 3.5, s);
  REQUIRE(part.size() == 1);
  CHECK(part[0].optical_depth == Approx(0.15).epsilon(1e-6));
  s.low_density = false;
  CHECK(low_density_segments(m, o, d, 1e12, s).empty());
}

TEST_CASE("Low density: a cloud without thin voxels gathers bit for bit as without the segments", "[null]") {
  const CloudMedium m = uniform_box(2.0);  // voxels 2 optical depths thick: beyond the band
  const CloudLighting l = sun_and_sky();
  const CloudBake bake = baked(m, l, 0.1);
  const CloudCamera cam = camera_on(m, 16, 12);
  GatherSettings off, on;
  on.low_density = true;
  auto a = gather_cloud(m, l, bake, cam, off);
  GatherStats stats;
  auto b = gather_cloud(m, l, bake, cam, on, {}, &stats);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->radiance == b->radiance);
  CHECK(stats.segments == 0);
}

TEST_CASE("Low density: the radiance is continuous as the density crosses the thin band", "[null]") {
  // A uniform box whose voxel optical depth tau sweeps across the band [0.25, 0.5] (the bake's
  // clear-air threshold 0.05 below it, so the diffusion exists on the whole sweep). With the blend
  // the radiance of the central ray changes by a small step per step of tau everywhere; with a
  // hard switch (blend 0) it jumps at tau = 0.25. The bound: no step inside the band more than 3
  // times the largest step outside it (where both solutions are smooth in tau), while the hard
  // switch's jump is more than 3 times that too (the test can see a seam).
  const CloudLighting l = sun_and_sky();
  const glm::dvec3 o(4.0, 3.0, 20.0), d = glm::normalize(glm::dvec3(0.05, 0.02, -1.0));
  const auto sweep = [&](double blend) {
    GatherSettings s;
    s.low_density = true;
    s.low_density_blend = blend;
    std::vector<double> tau, L;
    for (int k = 0; k <= 24; ++k) {
      const double t = 0.15 + 0.02 * k;  // 0.15 .. 0.63
      const CloudMedium m = uniform_box(t);
      const CloudBake bake = baked(m, l, 0.05);
      tau.push_back(t);
      L.push_back(ray_radiance(m, l, bake, o, d, s));
    }
    return std::pair{tau, L};
  };
  const auto [tau, smooth] = sweep(0.25);
  double inside = 0.0, outside = 0.0;
  for (std::size_t k = 1; k < tau.size(); ++k) {
    const double step = std::abs(smooth[k] - smooth[k - 1]);
    const bool in_band = tau[k] > 0.25 + 1e-9 && tau[k - 1] < 0.5 - 1e-9;
    (in_band ? inside : outside) = std::max(in_band ? inside : outside, step);
  }
  const auto [tau_hard, hard] = sweep(0.0);
  double jump = 0.0;
  for (std::size_t k = 1; k < tau_hard.size(); ++k)
    if (tau_hard[k - 1] <= 0.25 + 1e-9 && tau_hard[k] > 0.25) jump = std::abs(hard[k] - hard[k - 1]);
  std::printf("low density continuity: largest step of L per 0.02 of tau inside the band %.4e, outside %.4e; hard switch jump %.4e "
              "(L %.4e .. %.4e)\n",
              inside, outside, jump, smooth.front(), smooth.back());
  CHECK(inside <= 3.0 * outside);
  CHECK(jump > 3.0 * outside);
}

TEST_CASE("Low density: the pixel hierarchy against per-pixel evaluation on a soft ball", "[null]") {
  const CloudMedium m = soft_ball();
  const CloudLighting l = sun_and_sky();
  const CloudBake bake = baked(m, l, 0.1);
  const CloudCamera cam = camera_on(m, 48, 36);
  GatherSettings exact;
  exact.low_density = true;
  exact.cube_subcells = 1;
  exact.phase_subcells = 6;
  GatherSettings hier = exact;
  exact.hierarchical = false;
  hier.agree_tolerance = 0.2;
  GatherStats se, sh;
  auto a = gather_cloud(m, l, bake, cam, exact, {}, &se);
  auto b = gather_cloud(m, l, bake, cam, hier, {}, &sh);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  double peak = 0.0;
  for (float v : a->radiance) peak = std::max(peak, static_cast<double>(v));
  double worst = 0.0, sq = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a->radiance.size(); ++i) {
    if (a->transmittance[i] > 0.999f) continue;
    const double e = std::abs(double(b->radiance[i]) - double(a->radiance[i])) / double(a->radiance[i]);
    worst = std::max(worst, e);
    sq += e * e;
    ++n;
  }
  std::printf("low density hierarchy (48x36, tolerance %.2f): %llu of %llu pixels with segments exact, %llu interpolated; "
              "against per-pixel cubes: relative RMS %.3e, worst %.3e over %zu cloud pixels\n",
              hier.agree_tolerance, static_cast<unsigned long long>(sh.exact_pixels),
              static_cast<unsigned long long>(sh.exact_pixels + sh.interpolated_pixels),
              static_cast<unsigned long long>(sh.interpolated_pixels), std::sqrt(sq / double(n)), worst, n);
  CHECK(se.interpolated_pixels == 0);
  CHECK(sh.interpolated_pixels > 0);
  CHECK(sh.exact_pixels + sh.interpolated_pixels == se.exact_pixels);
  // Measured 19 of 556 interpolated, relative RMS 1.7e-3, worst 1.9e-2: neighbouring pixels'
  // convolutions differ by more than the tolerance almost everywhere on this small view, so most
  // blocks refine down to exact pixels.
  CHECK(worst < 0.03);
  // The segments add light: every cloud pixel is at least as bright as without them, less the
  // sky single scattering they replace (so not a strict inequality per pixel; on the total).
  GatherSettings off;
  auto c = gather_cloud(m, l, bake, cam, off);
  REQUIRE(c.ok());
  double with = 0.0, without = 0.0;
  for (std::size_t i = 0; i < a->radiance.size(); ++i) {
    with += a->radiance[i];
    without += c->radiance[i];
  }
  std::printf("low density: the image's total with / without the segments %.4f\n", with / without);
  CHECK(with > without);
}

TEST_CASE("Low density: a thin conservative box in a uniform sky looks like the sky (furnace)", "[null]") {
  // Albedo 1 in a uniform radiance 1: the exact radiance is 1 along every ray. The box (voxels of
  // optical depth 0.08, below the bake's clear-air threshold, so no diffusion) has only single
  // scattering without the segments; with them the orders up to the Poisson tail come back.
  CloudMedium m = uniform_box(0.08);
  m.albedo = 1.0;
  CloudLighting sky;
  sky.sky_zenith = sky.sky_horizon = 1.0;
  const CloudBake bake = baked(m, sky, 0.1);
  const CloudCamera cam = camera_on(m, 12, 9);
  GatherSettings off, on;
  on.low_density = true;
  auto a = gather_cloud(m, sky, bake, cam, off);
  auto b = gather_cloud(m, sky, bake, cam, on);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  double worst_off = 0.0, worst_on = 0.0;
  for (std::size_t i = 0; i < a->radiance.size(); ++i) {
    if (a->transmittance[i] > 0.999f) continue;
    worst_off = std::max(worst_off, std::abs(1.0 - double(a->radiance[i])));
    worst_on = std::max(worst_on, std::abs(1.0 - double(b->radiance[i])));
  }
  std::printf("low density furnace (voxel optical depth 0.08, albedo 1): worst |L - 1| %.4e without the segments, %.4e with\n",
              worst_off, worst_on);
  // Measured 0.131 without, 0.023 with: the bound holds the segments to it and to beating the
  // single scattering they replace.
  CHECK(worst_on < 0.03);
  CHECK(worst_on < 0.25 * worst_off);
}

TEST_CASE("Low density: the hierarchical gather is bit-identical for 0 and 3 worker threads", "[null]") {
  const CloudMedium m = soft_ball();
  const CloudLighting l = sun_and_sky();
  const CloudBake bake = baked(m, l, 0.1);
  const CloudCamera cam = camera_on(m, 20, 15);
  GatherSettings s;
  s.low_density = true;
  brume::jobs::JobSystem serial({.worker_threads = 0u});
  auto a = gather_cloud(m, l, bake, cam, s, brume::jobs::ParallelFor(serial));
  brume::jobs::JobSystem js({.worker_threads = 3u});
  auto b = gather_cloud(m, l, bake, cam, s, brume::jobs::ParallelFor(js));
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->radiance == b->radiance);
}

TEST_CASE("Low density: the hierarchy on degenerate image sizes (1 x 1, a row, a column, 9 x 9)", "[null]") {
  // Every pixel with segments is exact or interpolated, none left out, and the image matches the
  // per-pixel gather within the soft-ball test's bound.
  const CloudMedium m = soft_ball();
  const CloudLighting l = sun_and_sky();
  const CloudBake bake = baked(m, l, 0.1);
  for (const auto& [w, h] : {std::pair{1u, 1u}, std::pair{17u, 1u}, std::pair{1u, 17u}, std::pair{9u, 9u}}) {
    CloudCamera cam = camera_on(m, w, h);
    cam.vertical_fov_rad = 0.3;  // the ball's rim in view
    GatherSettings exact;
    exact.low_density = true;
    exact.cube_subcells = 1;
    exact.phase_subcells = 4;
    GatherSettings hier = exact;
    exact.hierarchical = false;
    hier.agree_tolerance = 0.5;
    GatherStats se, sh;
    auto a = gather_cloud(m, l, bake, cam, exact, {}, &se);
    auto b = gather_cloud(m, l, bake, cam, hier, {}, &sh);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(se.exact_pixels > 0);  // rays cross the ball's thin shell (17 x 1: 3 of them; the row is wide)
    CHECK(sh.exact_pixels + sh.interpolated_pixels == se.exact_pixels);
    std::printf("low density hierarchy %ux%u: %llu exact, %llu interpolated\n", w, h,
                static_cast<unsigned long long>(sh.exact_pixels), static_cast<unsigned long long>(sh.interpolated_pixels));
    for (std::size_t i = 0; i < a->radiance.size(); ++i)
      CHECK(std::abs(double(b->radiance[i]) - double(a->radiance[i])) <= 0.03 * double(a->radiance[i]) + 1e-9);
  }
}

TEST_CASE("Low density: bad gather settings are refused by name", "[null]") {
  const auto refused = [](GatherSettings s, const char* field) {
    const auto st = validate(s);
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().message.find(field) != std::string::npos);
  };
  GatherSettings s;
  s.low_density_below = -0.1;
  refused(s, "low_density_below");
  s = {};
  s.low_density_blend = std::nan("");
  refused(s, "low_density_blend");
  s = {};
  s.cube_subcells = 0;
  refused(s, "cube_subcells");
  s = {};
  s.phase_subcells = 65;
  refused(s, "phase_subcells");
  s = {};
  s.agree_tolerance = 1.0;
  refused(s, "agree_tolerance");
  s = {};
  CHECK(low_density_weight(s, 0.0) == 1.0);
  CHECK(low_density_weight(s, 0.25) == 1.0);
  CHECK(low_density_weight(s, 0.375) == Approx(0.5));
  CHECK(low_density_weight(s, 0.5) == 0.0);
  s.low_density_blend = 0.0;
  CHECK(low_density_weight(s, 0.2500001) == 0.0);
}

TEST_CASE("Low density: the pixel hierarchy at the default settings on a 64 x 48 view of the soft ball", "[null][slow]") {
  // The same comparison as above with the default cube (2 x 2 rays per bin), phase quadrature (12)
  // and agreement tolerance (0.05), on a frame where the ball spans ~30 pixels: how much of the
  // per-pixel work the hierarchy saves and what it costs in error.
  const CloudMedium m = soft_ball();
  const CloudLighting l = sun_and_sky();
  const CloudBake bake = baked(m, l, 0.1);
  const CloudCamera cam = camera_on(m, 64, 48);
  GatherSettings exact;
  exact.low_density = true;
  GatherSettings hier = exact;
  exact.hierarchical = false;
  GatherStats se, sh;
  brume::jobs::JobSystem js({.worker_threads = 1u});
  auto a = gather_cloud(m, l, bake, cam, exact, brume::jobs::ParallelFor(js), &se);
  auto b = gather_cloud(m, l, bake, cam, hier, brume::jobs::ParallelFor(js), &sh);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  double worst = 0.0, sq = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a->radiance.size(); ++i) {
    if (a->transmittance[i] > 0.999f) continue;
    const double e = std::abs(double(b->radiance[i]) - double(a->radiance[i])) / double(a->radiance[i]);
    worst = std::max(worst, e);
    sq += e * e;
    ++n;
  }
  std::printf("low density hierarchy (64x48, defaults): %llu of %llu pixels with segments exact (%llu segments); against "
              "per-pixel cubes: relative RMS %.3e, worst %.3e over %zu cloud pixels\n",
              static_cast<unsigned long long>(sh.exact_pixels), static_cast<unsigned long long>(se.exact_pixels),
              static_cast<unsigned long long>(se.segments), std::sqrt(sq / double(n)), worst, n);
  CHECK(sh.exact_pixels + sh.interpolated_pixels == se.exact_pixels);
  CHECK(sh.exact_pixels < se.exact_pixels);
  CHECK(worst < 0.02);
}

// The bake (incident radiance -> diffusion sources -> multigrid) against the analytic diffusion
// solution of a thick uniform slab under a normal sun, thread-count independence and bad input.
//
// Slab 0 < y < L (kappa, albedo a, g uniform), sun travelling -y with irradiance E at y = L:
// Q0 = q e^{kappa (y - L)}, q = a kappa E / (4 pi), Q1 = -g Q0 e_y. The diffusion equation
// -D I'' + sigma_a I = Q0 - (3 D Q1_y)' = q (1 + 3 D g kappa) e^{kappa (y - L)}, with Marshak's
// J . n_out = I / 2 at both faces (J_y = -D I' + 3 D Q1_y), has the solution
//   I = C e^{kappa (y - L)} + A cosh(k (y - L/2)) + B sinh(k (y - L/2)),
//   C = q (1 + 3 D g kappa) / (sigma_a - D kappa^2),  k = sqrt(sigma_a / D),
// with A, B from the two boundary conditions (solved below). Laterally the slab is 27 voxels of
// 2 m with Marshak faces too; their influence on the middle column decays as e^{-k 26 m} < 1e-6.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_bake.hpp"
#include "brume/jobs/job_system.hpp"
#include "clouds_test_support.hpp"

using namespace brume::clouds;

namespace {

constexpr std::uint32_t kLateral = 27;
constexpr double kLateralM = 2.0;

CloudMedium slab(std::uint32_t N, double L, double kappa, double albedo, double g) {
  CloudMedium m;
  m.size = {kLateral, N, kLateral};
  m.spacing_m = {kLateralM, L / N, kLateralM};
  m.extinction.assign(m.voxel_count(), static_cast<float>(kappa));
  m.albedo = albedo;
  m.g = g;
  return m;
}

struct SlabSolution {
  double C, A, B, k, kappa, L;
  double operator()(double y) const {
    return C * std::exp(kappa * (y - L)) + A * std::cosh(k * (y - L / 2)) + B * std::sinh(k * (y - L / 2));
  }
};

SlabSolution slab_solution(double L, double kappa, double a, double g, double E) {
  const double D = 1.0 / (3.0 * kappa * (1.0 - a * g)), sa = kappa * (1.0 - a), k = std::sqrt(sa / D);
  const double q = a * kappa * E / (4.0 * std::numbers::pi);
  const double C = q * (1.0 + 3.0 * D * g * kappa) / (sa - D * kappa * kappa);
  const double c = std::cosh(k * L / 2), s = std::sinh(k * L / 2), e = std::exp(-kappa * L);
  // y = 0:  A (-D k s - c/2) + B (D k c + s/2) = -e (D C kappa + 3 D g q - C/2)
  // y = L:  A (-D k s - c/2) + B (-D k c - s/2) = D C kappa + 3 D g q + C/2
  const double a11 = -D * k * s - c / 2, a12 = D * k * c + s / 2, b1 = -e * (D * C * kappa + 3 * D * g * q - C / 2);
  const double a21 = a11, a22 = -a12, b2 = D * C * kappa + 3 * D * g * q + C / 2;
  const double det = a11 * a22 - a12 * a21;
  return {C, (b1 * a22 - a12 * b2) / det, (a11 * b2 - a21 * b1) / det, k, kappa, L};
}

CloudBakeSettings tight() {
  CloudBakeSettings s;
  s.incident.rays_per_voxel = 1.5;  // the sun is normal: its transmittance is exact for any lattice
  s.solver.solve.tolerance = 1e-12;
  s.solver.solve.max_iterations = 200;
  return s;
}

}  // namespace

TEST_CASE("Bake: a thick slab under a normal sun converges to the analytic diffusion solution", "[null]") {
  const double L = 8.0, kappa = 2.0, a = 0.9, g = 0.85, E = 1.0;  // optical thickness 16
  const SlabSolution exact = slab_solution(L, kappa, a, g, E);
  CloudLighting light;
  light.sun_travel = {0.0, -1.0, 0.0};
  light.sun_irradiance = E;
  std::vector<double> worst;
  for (const std::uint32_t N : {8u, 16u, 32u, 64u}) {
    const CloudMedium m = slab(N, L, kappa, a, g);
    auto bake = bake_cloud(m, light, tight());
    REQUIRE(bake.ok());
    // Faces at y = L/4, L/2, 3L/4 (the mean of the two voxel centres either side) and the voxel
    // centres next to the faces, relative to the solution's maximum.
    double peak = 0.0;
    for (int i = 0; i <= 100; ++i) peak = std::max(peak, exact(L * i / 100.0));
    auto node = [&](std::uint32_t y) {
      return static_cast<double>(bake->i0[m.index(kLateral / 2, y, kLateral / 2)]);
    };
    double e = 0.0;
    for (const std::uint32_t f : {N / 4, N / 2, 3 * N / 4}) {
      const double got = 0.5 * (node(f - 1) + node(f));
      e = std::max(e, std::abs(got - exact(L * f / N)) / peak);
    }
    std::printf("bake slab N=%u: max error at y = L/4, L/2, 3L/4 relative to max I0 (%.5e): %.3e (%u cycles)\n", N, peak,
                e, bake->cycles);
    worst.push_back(e);
  }
  for (std::size_t i = 0; i + 1 < worst.size(); ++i) {
    const double order = brume::clouds::test::observed_order(worst[i], worst[i + 1]);
    std::printf("bake slab: observed order %.3f\n", order);
    // kappa h = 2 at N = 8 is far from resolved: the order approaches 2 from below.
    if (i + 2 == worst.size()) CHECK(order >= 1.9);
    CHECK(order >= 1.6);
  }
  CHECK(worst.back() < 1e-3);
}

TEST_CASE("Bake: bit-identical for 0, 1 and 3 worker threads; an unlit cloud is dark", "[null]") {
  CloudMedium m;
  m.size = {10, 8, 9};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.resize(m.voxel_count());
  for (std::size_t i = 0; i < m.voxel_count(); ++i) m.extinction[i] = static_cast<float>(0.4 * static_cast<double>((i * 7) % 11) / 10.0);
  CloudLighting light;
  light.sun_travel = glm::normalize(glm::dvec3(0.3, -0.9, 0.2));
  light.sun_irradiance = 1.0;
  light.sky_zenith = 0.05;
  light.sky_horizon = 0.1;
  std::vector<float> first;
  for (const std::uint32_t workers : {0u, 1u, 3u}) {
    brume::jobs::JobSystem js({.worker_threads = workers});
    auto bake = bake_cloud(m, light, CloudBakeSettings{}, &js);
    REQUIRE(bake.ok());
    std::vector<float> all = bake->i0;
    for (const glm::vec3& j : bake->flux) all.insert(all.end(), {j.x, j.y, j.z});
    if (first.empty()) first = all;
    CHECK(all == first);
  }
  auto dark = bake_cloud(m, CloudLighting{}, CloudBakeSettings{});
  REQUIRE(dark.ok());
  for (const float v : dark->i0) CHECK(v == 0.0f);
}

TEST_CASE("Bake: bad settings are refused by name", "[null]") {
  CloudMedium m;
  m.size = {2, 2, 2};
  m.extinction.assign(8, 1.0f);
  CloudBakeSettings s;
  s.empty_optical_depth = -1.0;
  auto r = bake_cloud(m, CloudLighting{}, s);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("empty_optical_depth"));
  s = {};
  m.size = {16, 16, 16};  // large enough that one cycle is not a direct solve
  m.extinction.assign(m.voxel_count(), 1.0f);
  s.solver.solve.max_iterations = 1;
  s.solver.solve.tolerance = 1e-15;
  CloudLighting light;
  light.sun_irradiance = 1.0;
  auto r2 = bake_cloud(m, light, s);
  REQUIRE_FALSE(r2.ok());
  CHECK_THAT(r2.error().message, Catch::Contains("residual"));
}

TEST_CASE("Bake: progress reports the incident walk, then the solve, never going back, ending at 1", "[null]") {
  CloudMedium m;
  m.size = {6, 5, 4};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.assign(m.voxel_count(), 0.8f);
  CloudLighting light;
  light.sun_travel = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
  light.sun_irradiance = 1.0;
  light.sky_zenith = 0.1;
  light.sky_horizon = 0.1;  // sun + all 96 bins: 97 directions, one call each
  std::vector<std::pair<std::string, double>> calls;
  CloudBakeSettings s;
  s.progress = [&](std::string_view stage, double f) { calls.emplace_back(std::string(stage), f); };
  auto bake = bake_cloud(m, light, s);
  REQUIRE(bake.ok());
  REQUIRE(calls.size() == 97 + 2);
  for (std::size_t i = 0; i < 97; ++i) {
    CHECK(calls[i].first == "incident");
    CHECK(calls[i].second > (i == 0 ? 0.0 : calls[i - 1].second));
  }
  CHECK(calls[96].second == 1.0);
  CHECK(calls[97] == std::pair<std::string, double>{"solve", 0.0});
  CHECK(calls[98] == std::pair<std::string, double>{"solve", 1.0});
}

TEST_CASE("Bake: the Marshak A reaches the solve (a larger A keeps more light in) and 0 is refused by name", "[null]") {
  // A is the extrapolation length's factor: a larger A lets less diffuse light out through the
  // faces, so every I0 grows with it.
  CloudMedium m;
  m.size = {6, 6, 6};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.assign(m.voxel_count(), 2.0f);
  CloudLighting light;
  light.sun_irradiance = 1.0;
  CloudBakeSettings s;
  auto one = bake_cloud(m, light, s);
  s.marshak_A = 2.0;
  auto two = bake_cloud(m, light, s);
  REQUIRE(one.ok());
  REQUIRE(two.ok());
  for (std::size_t i = 0; i < m.voxel_count(); ++i) CHECK(two->i0[i] > one->i0[i]);
  s.marshak_A = 0.0;
  auto bad = bake_cloud(m, light, s);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("marshak_A"));
}

TEST_CASE("Bake: delta-Eddington keeps sigma_tr and sigma_a and a slab bakes to the scaled slab's analytic solution", "[null]") {
  // The scaling moves f = g^2 of the phase into the unscattered beam; the diffusion's two
  // coefficients are identities of it: kappa' (1 - a' g') = kappa (1 - a g), kappa' (1 - a') = kappa (1 - a).
  CloudBakeSettings s = tight();
  s.delta_eddington = true;
  for (const double g : {-0.9, -0.3, 0.0, 0.4, 0.85, 0.95}) {
    for (const double a : {0.0, 0.5, 0.9, 0.99, 1.0}) {
      CloudMedium m;
      m.size = {1, 1, 1};
      m.extinction = {3.0f};
      m.albedo = a;
      m.g = g;
      const CloudMedium t = transport_medium(m, s);
      const double k = 3.0, kt = t.extinction[0];
      CHECK(kt * (1.0 - t.albedo * t.g) == Approx(k * (1.0 - a * g)).epsilon(1e-6));
      CHECK(kt * (1.0 - t.albedo) == Approx(k * (1.0 - a)).margin(1e-6));
      CHECK(t.albedo >= 0.0);
      CHECK(t.albedo <= 1.0);
      CHECK(std::abs(t.g) < 1.0);
      if (g <= 0.0) CHECK(kt == Approx(k).epsilon(1e-7));  // no forward peak: unchanged
    }
  }
  // A thick slab under a normal sun: the bake of the scaled medium is the slab of kappa', a', g'.
  const double L = 8.0, kappa = 2.0, a = 0.9, g = 0.85, E = 1.0;
  const double f = g * g, kp = kappa * (1.0 - a * f), ap = a * (1.0 - f) / (1.0 - a * f), gp = g / (1.0 + g);
  const SlabSolution exact = slab_solution(L, kp, ap, gp, E);
  CloudLighting light;
  light.sun_travel = {0.0, -1.0, 0.0};
  light.sun_irradiance = E;
  const std::uint32_t N = 32;
  const CloudMedium m = slab(N, L, kappa, a, g);
  auto bake = bake_cloud(m, light, s);
  REQUIRE(bake.ok());
  double peak = 0.0;
  for (int i = 0; i <= 100; ++i) peak = std::max(peak, exact(L * i / 100.0));
  auto node = [&](std::uint32_t y) { return static_cast<double>(bake->i0[m.index(kLateral / 2, y, kLateral / 2)]); };
  double e = 0.0;
  for (const std::uint32_t face : {N / 4, N / 2, 3 * N / 4})
    e = std::max(e, std::abs(0.5 * (node(face - 1) + node(face)) - exact(L * face / N)) / peak);
  // The sun's voxel-average transmittance is the scaled beam's: (e^{-k' y0} - e^{-k' y1}) / (k' h) below the top face.
  const double h = L / N;
  const double top = static_cast<double>(bake->incident.sun_transmittance[m.index(kLateral / 2, N - 1, kLateral / 2)]);
  std::printf("bake slab, delta-Eddington, N=%u: max error relative to max I0 (%.5e): %.3e; top voxel T %.6f\n", N, peak, e, top);
  CHECK(top == Approx((1.0 - std::exp(-kp * h)) / (kp * h)).epsilon(1e-5));
  // kappa' h = 0.17 here (0.5 unscaled): better resolved than the plain slab at the same N (2.8e-3).
  CHECK(e < 1.5e-3);
}

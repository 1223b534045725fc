// The cloud's cell-centred assembly (Marshak ghost values at empty voxels) against closed forms
// of a slab of cloud, symmetry, and field validation.
//
// Slab: full voxels over 0 < x < L, empty beyond (here: outside the grid). With uniform kappa,
// albedo a, g: D = 1 / (3 kappa (1 - a g)), sigma_a = kappa (1 - a), k = sqrt(sigma_a / D), and
// Marshak's J . n_out = I0 / 2 with J = -D I0' + 3 D Q1 at both faces:
//   uniform Q0, Q1 = 0: I0 = (Q0 / sigma_a)(1 - c cosh(k (x - L/2))), c = 1 / (cosh(kL/2) + 2 D k sinh(kL/2));
//   Q0 = 0, uniform Q1 along x: I0 = beta sinh(k (x - L/2)), beta = 3 D Q1 / (D k cosh(kL/2) + sinh(kL/2) / 2).
// The slab's lateral extent (31 voxels of 4 m, Marshak there too) is wide enough that the middle
// column does not see the lateral faces: their influence decays at least as e^{-k 62 m} < 1e-14.
// (Inside, the solution is laterally constant, so the coarse lateral voxels add no error there.)
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/clouds/cloud_diffusion.hpp"
#include "brume/clouds/diffusion_solver.hpp"
#include "clouds_test_support.hpp"

using namespace brume::clouds;
using namespace brume::clouds::test;

namespace {

constexpr double kL = 4.0;
constexpr std::uint32_t kLateral = 31;

CloudDiffusionInput cloud_slab(std::uint32_t N, double kappa, double albedo, double g, double q0, double q1x,
                               double lateral_m = 4.0) {
  CloudDiffusionInput in;
  in.size = {N, kLateral, kLateral};
  in.spacing = {kL / N, lateral_m, lateral_m};
  const std::size_t n = static_cast<std::size_t>(N) * kLateral * kLateral;
  in.extinction.assign(n, static_cast<float>(kappa));
  in.albedo = albedo;
  in.g = g;
  in.q0.assign(n, static_cast<float>(q0));
  in.q1.assign(n, glm::vec3(static_cast<float>(q1x), 0.0f, 0.0f));
  return in;
}

// 1e-12 by default: above the residual's rounding floor of these problems, far below their errors.
std::vector<double> solve_cloud(const CloudDiffusionInput& in, double tolerance = 1e-12) {
  REQUIRE(validate(in).ok());
  DiffusionSolverSettings s;
  s.solve.tolerance = tolerance;
  s.solve.max_iterations = 300;
  auto r = solve_diffusion(assemble_cloud_diffusion(in), s);
  REQUIRE(r.ok());
  REQUIRE(r->converged);
  return r->phi;
}

// I0 at x = N / 4 h (a face between two voxel centres: their mean) on the middle column.
double middle_column_at(const CloudDiffusionInput& in, const std::vector<double>& phi, std::uint32_t face) {
  const std::size_t row = (static_cast<std::size_t>(kLateral / 2) * kLateral + kLateral / 2) * in.size[0];
  return 0.5 * (phi[row + face - 1] + phi[row + face]);
}

}  // namespace

TEST_CASE("Cloud slab, uniform Q0: second-order convergence to the Marshak closed form", "[null]") {
  // kappa, albedo and g chosen so that k L spans a thin and a thick slab.
  struct Medium {
    double kappa, albedo, g;
  };
  for (const Medium m : {Medium{1.0, 0.5, 0.0}, Medium{2.0, 0.9, 0.85}}) {
    const double D = 1.0 / (3.0 * m.kappa * (1.0 - m.albedo * m.g)), sa = m.kappa * (1.0 - m.albedo);
    const double k = std::sqrt(sa / D);
    const double c = 1.0 / (std::cosh(k * kL / 2) + 2.0 * D * k * std::sinh(k * kL / 2));
    const double Q0 = 0.3;
    auto exact = [&](double x) { return Q0 / sa * (1.0 - c * std::cosh(k * (x - kL / 2))); };
    std::vector<double> err_quarter, err_middle;
    for (const std::uint32_t N : {8u, 16u, 32u}) {
      const auto in = cloud_slab(N, m.kappa, m.albedo, m.g, Q0, 0.0);
      const auto phi = solve_cloud(in);
      err_quarter.push_back(middle_column_at(in, phi, N / 4) - exact(kL / 4));
      err_middle.push_back(middle_column_at(in, phi, N / 2) - exact(kL / 2));
    }
    for (std::size_t i = 0; i + 1 < err_quarter.size(); ++i) {
      print_order("cloud slab Q0 kappa=" + std::to_string(m.kappa) + " x=L/4", kL / (8 << i), err_quarter[i],
                  err_quarter[i + 1]);
      print_order("cloud slab Q0 kappa=" + std::to_string(m.kappa) + " x=L/2", kL / (8 << i), err_middle[i],
                  err_middle[i + 1]);
      CHECK(observed_order(err_quarter[i], err_quarter[i + 1]) >= 1.9);
      CHECK(observed_order(err_middle[i], err_middle[i + 1]) >= 1.9);
    }
  }
}

TEST_CASE("Cloud slab, uniform Q1: the div(3 D Q1) source and its Marshak term, second order", "[null]") {
  const double kappa = 1.0, albedo = 0.8, g = 0.5;
  const double D = 1.0 / (3.0 * kappa * (1.0 - albedo * g)), sa = kappa * (1.0 - albedo);
  const double k = std::sqrt(sa / D), Q1 = 0.2;
  const double beta = 3.0 * D * Q1 / (D * k * std::cosh(k * kL / 2) + std::sinh(k * kL / 2) / 2.0);
  auto exact = [&](double x) { return beta * std::sinh(k * (x - kL / 2)); };
  std::vector<double> err_lo, err_hi;
  for (const std::uint32_t N : {8u, 16u, 32u}) {
    const auto in = cloud_slab(N, kappa, albedo, g, 0.0, Q1);
    const auto phi = solve_cloud(in);
    err_lo.push_back(middle_column_at(in, phi, N / 4) - exact(kL / 4));
    err_hi.push_back(middle_column_at(in, phi, 3 * N / 4) - exact(3 * kL / 4));
    // Light scattered towards +x: more diffuse radiance on the +x side, antisymmetric about L/2.
    CHECK(middle_column_at(in, phi, 3 * N / 4) > 0.0);
    CHECK(middle_column_at(in, phi, 3 * N / 4) == Approx(-middle_column_at(in, phi, N / 4)).epsilon(1e-9));
  }
  for (std::size_t i = 0; i + 1 < err_lo.size(); ++i) {
    print_order("cloud slab Q1 x=L/4", kL / (8 << i), err_lo[i], err_lo[i + 1]);
    print_order("cloud slab Q1 x=3L/4", kL / (8 << i), err_hi[i], err_hi[i + 1]);
    CHECK(observed_order(err_lo[i], err_lo[i + 1]) >= 1.9);
    CHECK(observed_order(err_hi[i], err_hi[i + 1]) >= 1.9);
  }
}

TEST_CASE("Cloud slab, conservative scattering (albedo 1): the Marshak parabola at second order", "[null]") {
  // sigma_a = 0: -D I0'' = Q0 with J . n_out = I0 / (2 A) at both faces gives
  // I0 = Q0 x (L - x) / (2 D) + A Q0 L. Sampled over g (backward to strongly forward) and A.
  // Without absorption the lateral faces' influence decays only through the x faces' leakage,
  // as e^{-pi d / (L + 4 A D)} (d the distance): 400 m voxels put them 6 km away.
  const double kappa = 1.5, Q0 = static_cast<float>(0.4);  // the value the float grid holds
  for (const double g : {-0.5, 0.0, 0.9})
    for (const double A : {1.0, 2.5}) {
      const double D = 1.0 / (3.0 * kappa * (1.0 - g));
      auto exact = [&](double x) { return Q0 * x * (kL - x) / (2.0 * D) + A * Q0 * kL; };
      std::vector<double> err;
      for (const std::uint32_t N : {8u, 16u, 32u}) {
        auto in = cloud_slab(N, kappa, 1.0, g, Q0, 0.0, 400.0);
        in.marshak_A = A;
        const auto phi = solve_cloud(in);
        // At a voxel centre: the mean of two centres at a face happens to be exact for this
        // parabola (the discrete solution is the parabola plus a constant of order h^2).
        const std::size_t row = (static_cast<std::size_t>(kLateral / 2) * kLateral + kLateral / 2) * in.size[0];
        err.push_back(phi[row + N / 4] - exact((N / 4 + 0.5) * in.spacing[0]));
      }
      for (std::size_t i = 0; i + 1 < err.size(); ++i) {
        print_order("cloud slab albedo 1 g=" + std::to_string(g) + " A=" + std::to_string(A) + " voxel N/4", kL / (8 << i),
                    err[i], err[i + 1]);
        CAPTURE(g, A);
        CHECK(observed_order(err[i], err[i + 1]) >= 1.9);
      }
    }
}

TEST_CASE("Cloud: empty voxels inside the grid are boundaries too, and mirror symmetry holds", "[null]") {
  // A ball of cloud with a hole, mirror-symmetric in x; empty voxels (kappa = 0) around and inside.
  CloudDiffusionInput in;
  in.size = {24, 20, 16};
  in.spacing = {1.0, 0.5, 1.0};
  const std::size_t n = static_cast<std::size_t>(24) * 20 * 16;
  in.extinction.assign(n, 0.0f);
  in.q0.assign(n, 0.0f);
  in.q1.assign(n, glm::vec3(0.0f));
  for (std::uint32_t k = 0; k < 16; ++k)
    for (std::uint32_t j = 0; j < 20; ++j)
      for (std::uint32_t i = 0; i < 24; ++i) {
        const double x = i + 0.5 - 12.0, y = (j + 0.5) * 0.5 - 5.0, z = k + 0.5 - 8.0;
        const double r = std::sqrt(x * x + y * y + z * z);
        if (r > 7.0 || r < 2.0) continue;
        const std::size_t p = (static_cast<std::size_t>(k) * 20 + j) * 24 + i;
        in.extinction[p] = static_cast<float>(0.5 + 0.4 * std::cos(r));
        in.q0[p] = static_cast<float>(1.0 + 0.1 * y);
        in.q1[p] = glm::vec3(0.0f, 0.05f, static_cast<float>(0.02 * z));
      }
  const auto phi = solve_cloud(in);
  double peak = 0.0;
  for (std::uint32_t k = 0; k < 16; ++k)
    for (std::uint32_t j = 0; j < 20; ++j)
      for (std::uint32_t i = 0; i < 24; ++i) {
        const std::size_t p = (static_cast<std::size_t>(k) * 20 + j) * 24 + i;
        const std::size_t q = (static_cast<std::size_t>(k) * 20 + j) * 24 + (23 - i);
        CAPTURE(i, j, k);
        CHECK(phi[p] == Approx(phi[q]).epsilon(1e-10).margin(1e-14));
        if (in.extinction[p] == 0.0f) CHECK(phi[p] == 0.0);
        peak = std::max(peak, phi[p]);
      }
  CHECK(peak > 0.0);
}

TEST_CASE("Cloud input validation names the field", "[null]") {
  const auto good = cloud_slab(8, 1.0, 0.5, 0.0, 1.0, 0.0);
  REQUIRE(validate(good).ok());
  auto expect = [](CloudDiffusionInput in, const char* field) {
    const auto st = validate(in);
    REQUIRE_FALSE(st.ok());
    CHECK_THAT(st.error().message, Catch::StartsWith(field));
  };
  auto a = good;
  a.albedo = 1.5;
  expect(a, "albedo");
  a = good;
  a.g = 1.0;
  expect(a, "g");
  a = good;
  a.extinction[5] = -1.0f;
  expect(a, "extinction");
  a = good;
  a.extinction.pop_back();
  expect(a, "extinction");
  a = good;
  a.q0[3] = std::nanf("");
  expect(a, "q0");
  a = good;
  a.q1.resize(3);
  expect(a, "q1");
  a = good;
  a.spacing[1] = 0.0;
  expect(a, "spacing");
  a = good;
  a.marshak_A = 0.0;
  expect(a, "marshak_A");
  a = good;
  a.size[2] = 0;
  expect(a, "size");
}

// Energy of the image-space dipole gather on a flat plane: its integral of the kernel against
// Rd_total (uniform light), against a closed form and quadrature (half-lit plane), and the area-
// weighted pattern's second-order convergence. The error table is docs/translucent_brdf/energy_vs_samples.md.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/translucent_brdf/dipole.hpp"
#include "brume/translucent_brdf/dipole_plane_gather.hpp"
#include "brume/translucent_brdf/dipole_sample_pattern.hpp"
#include "translucent_brdf_test_support.hpp"

using namespace brume::translucent_brdf;

namespace {

// Table 1's green channels (1/mm), and two corners of the range.
const DipoleMaterial kMaterials[] = {{2.39, 0.0034, 1.3}, {0.21, 0.077, 1.3}, {5.47, 0.0028, 1.3},
                                     {1.59, 0.07, 1.3},   {1.0, 1.0, 1.0},     {30.0, 0.01, 2.0}};

// integral of Rd over the half-plane x < -x0 (x0 > 0): chord angle 2 acos(x0 / r) at radius r.
double dark_side(const DipoleCoefficients& c, double x0) {
  const double far = x0 + 60.0 / c.sigma_tr + 1e4 * c.zv;
  return quad::integrate_log_r([&](double r) { return 2.0 * std::acos(std::min(1.0, x0 / r)) * r * dipole_rd(c, r); },
                               x0, far, 600);
}

}  // namespace

TEST_CASE("Uniformly lit plane: the gather's kernel integral is Rd_total for every sample count", "[null][translucent_brdf]") {
  for (const DipoleMaterial& m : kMaterials) {
    const DipoleCoefficients c = dipole_coefficients(m);
    for (int n : {1, 2, 16, 64, 256}) {
      INFO("sigma_s' " << m.sigma_s_prime << " sigma_a " << m.sigma_a << " N " << n);
      CHECK(plane_gather(c, n, 0.0, [](double, double) { return 1.0; }) == Approx(dipole_rd_total(c)).epsilon(1e-12));
    }
  }
}

TEST_CASE("Half-lit plane: the gather converges to the exact share within Monte Carlo's 3 sigma", "[null][translucent_brdf]") {
  // Each sample's value is Rd_total or 0 (lit or not), so plain Monte Carlo would have the standard
  // deviation Rd_total sqrt(p (1 - p) / N), p the lit share; stratified radii and golden-angle turns
  // must do no worse. At the edge itself (x0 = 0) the exact share is 1/2 by symmetry; 1 zr inside
  // the shadow the dark side's integral comes from quadrature.
  for (const DipoleMaterial& m : kMaterials) {
    const DipoleCoefficients c = dipole_coefficients(m);
    const double total = dipole_rd_total(c);
    for (double x0 : {0.0, c.zr}) {
      const double exact = x0 == 0.0 ? 0.5 * total : total - dark_side(c, x0);
      const double p = exact / total;
      for (int n : {16, 64, 256, 1024}) {
        INFO("sigma_s' " << m.sigma_s_prime << " sigma_a " << m.sigma_a << " x0 " << x0 << " N " << n);
        const double got = plane_gather(c, n, 0.0, [x0](double x, double) { return x > -x0 ? 1.0 : 0.0; });
        CHECK(std::fabs(got - exact) <= 3.0 * total * std::sqrt(p * (1.0 - p) / n));
      }
    }
  }
}

TEST_CASE("Pixel snapping is the gather's only bias: it vanishes as the pitch shrinks", "[null][translucent_brdf]") {
  for (const DipoleMaterial& m : kMaterials) {
    const DipoleCoefficients c = dipole_coefficients(m);
    INFO("sigma_s' " << m.sigma_s_prime << " sigma_a " << m.sigma_a);
    const auto uniform = [](double, double) { return 1.0; };
    // A pitch of 1e-7 zr moves no aimed point by more than 1e-7 zr: Rd changes by ~1e-7 relative.
    CHECK(plane_gather(c, 256, 1e-7 * c.zr, uniform) == Approx(dipole_rd_total(c)).epsilon(1e-5));
    // A pitch of 2 zr puts the innermost samples on the centre pixel, whose Rd(0) they weigh by
    // 1 / Rd(r_k): the bias is visible (> 1%) — what image-space gathers at coarse pitch pay.
    CHECK(std::fabs(plane_gather(c, 256, 2.0 * c.zr, uniform) / dipole_rd_total(c) - 1.0) > 0.01);
  }
}

TEST_CASE("The area-weighted pattern converges at second order to the mass within its radius", "[null][translucent_brdf]") {
  for (const DipoleMaterial& m : kMaterials) {
    const DipoleCoefficients c = dipole_coefficients(m);
    const double max_r = dipole_sample_radius(c, 0.999);
    const double within = dipole_rd_within(c, max_r);
    double prev = 0.0;
    for (int n : {16, 64, 256, 1024}) {
      INFO("sigma_s' " << m.sigma_s_prime << " sigma_a " << m.sigma_a << " N " << n);
      const auto pattern = dipole_sample_pattern(m, n, max_r);
      REQUIRE(pattern.ok());
      CHECK(pattern->size() == static_cast<std::size_t>(n));
      const double err = std::fabs(pattern_kernel_integral(c, *pattern) / within - 1.0);
      // The midpoint rule's error falls as 1/N^2 (1/16 per 4x); 0.15 allows the pre-asymptotic start.
      if (n > 16) CHECK(err < 0.15 * prev);
      prev = err;
    }
    CHECK(prev < 2e-4);
  }
}

TEST_CASE("Bad pattern input is an error naming the parameter", "[null][translucent_brdf]") {
  const DipoleMaterial m{1.0, 0.1, 1.3};
  CHECK_THAT(dipole_sample_pattern(m, 0, 1.0).error().message, Catch::Contains("n = 0"));
  CHECK_THAT(dipole_sample_pattern(m, 4, -1.0).error().message, Catch::Contains("max_radius"));
  CHECK_THAT(dipole_sample_pattern(m, 4, std::numeric_limits<double>::infinity()).error().message,
             Catch::Contains("max_radius"));
  CHECK_THAT(dipole_sample_pattern({1.0, 0.1, 0.2}, 4, 1.0).error().message, Catch::Contains("eta"));
  // No scattering: one sample covering the disc, and the integral is 0.
  const auto none = dipole_sample_pattern({0.0, 1.0, 1.3}, 8, 2.0);
  REQUIRE(none.ok());
  CHECK(pattern_kernel_integral(dipole_coefficients({0.0, 1.0, 1.3}), *none) == 0.0);
}

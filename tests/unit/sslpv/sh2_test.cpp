// 2-band SH against quadrature on the sphere (sslpv_test_support.hpp's Gauss-Legendre x uniform-phi rule).
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/math/constants.hpp"
#include "brume/sslpv/sh2.hpp"
#include "sslpv_test_support.hpp"
#include "brume/test/reference_data.hpp"

using namespace brume::sslpv;
using brume::math::kPi;
using test::sphere_rule;

TEST_CASE("The basis is orthonormal on the sphere and carries flux 2 sqrt(pi) c0", "[null]") {
  const auto rule = sphere_rule({0, 0, 1}, 8, 16, false);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0.0;
      for (const auto& q : rule) s += q.weight * sh2_basis(q.w)[i] * sh2_basis(q.w)[j];
      CHECK(s == Approx(i == j ? 1.0 : 0.0).margin(1e-14));
    }
  const Sh2 c{0.7, -0.2, 0.4, 0.1};
  double flux = 0.0;
  for (const auto& q : rule) flux += q.weight * sh2_eval(c, q.w);
  CHECK(sh2_flux(c) == Approx(flux).epsilon(1e-14));
}

TEST_CASE("Clamped cosine projection equals the hemisphere integral of max(0, n.w) Y_k for many normals", "[null]") {
  for (const Dir3 n : test::test_directions(300)) {
    // max(0, n.w) vanishes off the hemisphere about n: integrate it there, where it is smooth.
    const auto rule = sphere_rule(n, 8, 16, true);
    Sh2 q{};
    for (const auto& r : rule)
      for (int k = 0; k < 4; ++k) q[k] += r.weight * test::dot(n, r.w) * sh2_basis(r.w)[k];
    const Sh2 c = sh2_clamped_cosine(n);
    for (int k = 0; k < 4; ++k) CHECK(c[k] == Approx(q[k]).margin(1e-13));
  }
}

TEST_CASE("c10 in the normal frame is the projection of the intensity on the basis function rotated to n", "[null]") {
  // Y10 rotated so that its axis is n is sqrt(3/4pi) (n.w); the projection of sum c_k Y_k on it.
  const auto rule = sphere_rule(test::normalize({0.3, -0.5, 0.8124}), 8, 16, false);
  const Sh2 cases[] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {0.8, -0.3, 0.55, 0.25}};
  for (const Sh2& c : cases)
    for (const Dir3 n : test::test_directions(300)) {
      double q = 0.0;
      for (const auto& r : rule) q += r.weight * sh2_eval(c, r.w) * kY1 * test::dot(n, r.w);
      CHECK(sh2_c10_in_normal_frame(c, n) == Approx(q).margin(1e-13));
    }
}

TEST_CASE("Exit factor equals (1/pi) times the un-weighted hemisphere integral of I, with the reference coefficients",
          "[null]") {
  const auto ref = brume::test::load_reference("lpv_propagation.json");
  const auto& exit = ref.at("exit");
  const double k00 = exit.at("coef_c00_in_(1/(pi A))*int_hemi").get<double>();
  const double k10 = exit.at("coef_c10_in_(1/(pi A))*int_hemi").get<double>();
  // c = (1,0,0,0) and c = (0,0,1,0) about n = +z give the two coefficients alone.
  CHECK(sh2_exit_factor({1, 0, 0, 0}, {0, 0, 1}) == Approx(k00).epsilon(1e-14));
  CHECK(sh2_exit_factor({0, 0, 1, 0}, {0, 0, 1}) == Approx(k10).epsilon(1e-14));
  const Sh2 cases[] = {{1, 0, 0, 0}, {0.8, -0.3, 0.55, 0.25}, {0.2, 0.9, -0.4, -0.6}};
  for (const Sh2& c : cases)
    for (const Dir3 n : test::test_directions(200)) {
      const auto rule = sphere_rule(n, 8, 16, true);
      double q = 0.0;
      for (const auto& r : rule) q += r.weight * sh2_eval(c, r.w);
      CHECK(sh2_exit_factor(c, n) == Approx(q / kPi).margin(1e-13));
    }
}

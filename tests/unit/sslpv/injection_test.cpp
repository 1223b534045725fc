// Injection math: RSM texel solid angles against the exact frustum and the reference sums, Fresnel
// transmittance against its closed forms and reciprocity, Snell's law, and the texels' virtual
// point lights (flux T Phi each, SH by quadrature) in the grid.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "brume/math/constants.hpp"
#include "brume/sslpv/interface_optics.hpp"
#include "brume/sslpv/lpv_injection.hpp"
#include "brume/sslpv/rsm_solid_angle.hpp"
#include "brume/sslpv/sslpv_error.hpp"
#include "brume/test/reference_data.hpp"
#include "sslpv_test_support.hpp"

using namespace brume::sslpv;
using brume::math::kPi;

TEST_CASE("RSM texel solid angles sum to the reference sums, and to the exact frustum within 1e-4", "[null]") {
  const auto ref = brume::test::load_reference("lpv_propagation.json").at("rsm_injection");
  const double exact = ref.at("exact_2pi_over_3").get<double>();
  CHECK(rsm_frustum_solid_angle({kPi / 2, 1.0, 1, 1}) == Approx(exact).epsilon(1e-14));
  for (const auto& r : ref.at("results")) {
    const auto n = r.at("N").get<std::uint32_t>();
    const ShadowMapDesc d{kPi / 2, 1.0, n, n};
    const double sum = rsm_solid_angle_sum(d);
    INFO("N = " << n);
    CHECK(sum == Approx(r.at("sum_dw").get<double>()).epsilon(1e-12));
    // The midpoint rule's error falls as 1/N^2; from N = 64 on it is below 1e-4.
    if (n >= 64) CHECK(std::fabs(sum / exact - 1.0) < 1e-4);
  }
  const auto& a = ref.at("fov60_aspect1.5_N256");
  // 256 texels across the width and square texels: 384 down the height (alpha is height / width).
  const ShadowMapDesc d{kPi / 3, 1.5, 256, 384};
  CHECK(rsm_solid_angle_sum(d) == Approx(a.at("sum").get<double>()).epsilon(1e-12));
  CHECK(rsm_frustum_solid_angle(d) == Approx(a.at("exact").get<double>()).epsilon(1e-14));
}

TEST_CASE("Texel sums meet the exact frustum over the range of FOV and aspect ratios", "[null]") {
  for (const double fov_deg : {1.0, 30.0, 60.0, 90.0, 120.0, 150.0})
    for (const double alpha : {0.25, 0.5, 1.0, 1.777, 3.0}) {
      const ShadowMapDesc d{fov_deg * kPi / 180.0, alpha, 256, 256};
      INFO("fov " << fov_deg << " alpha " << alpha);
      // Wide maps converge slower (cos^3 varies more per texel): 1e-4 up to 120 degrees, 1e-3 beyond.
      CHECK(std::fabs(rsm_solid_angle_sum(d) / rsm_frustum_solid_angle(d) - 1.0) < (fov_deg > 120.0 ? 1e-3 : 1e-4));
    }
}

TEST_CASE("Bad shadow maps are rejected naming the field", "[null]") {
  const ShadowMapDesc bad[] = {{0.0, 1, 4, 4}, {kPi, 1, 4, 4}, {1.0, 0.0, 4, 4}, {1.0, std::nan(""), 4, 4}, {1.0, 1, 0, 4}};
  const char* field[] = {"fov", "fov", "alpha", "alpha", "resolution"};
  for (int i = 0; i < 5; ++i) {
    const auto st = validate_shadow_map(bad[i]);
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().code == static_cast<int>(SslpvErrc::bad_shadow_map));
    CHECK(st.error().message.find(field[i]) != std::string::npos);
  }
  CHECK(validate_shadow_map({1.0, 1.0, 1, 1}).ok());
}

TEST_CASE("Fresnel transmittance: normal incidence, Brewster angle, grazing, reciprocity, total reflection", "[null]") {
  for (const double eta : {1.0, 1.1, 1.33, 1.5, 2.0, 2.5}) {
    INFO("eta " << eta);
    const double r0 = (eta - 1.0) / (eta + 1.0);
    CHECK(fresnel_transmittance(1.0, eta) == Approx(1.0 - r0 * r0).epsilon(1e-14));
    // At Brewster's angle (tan = eta) Rp = 0 and Rs = cos^2(2 theta_B)... = ((eta^2 - 1)/(eta^2 + 1))^2.
    const double cb = 1.0 / std::sqrt(1.0 + eta * eta);
    const double rs = (eta * eta - 1.0) / (eta * eta + 1.0);
    CHECK(fresnel_transmittance(cb, eta) == Approx(1.0 - 0.5 * rs * rs).epsilon(1e-13));
    CHECK(fresnel_transmittance(0.0, eta) == Approx(eta == 1.0 ? 1.0 : 0.0).margin(1e-12));
    for (int i = 1; i <= 50; ++i) {
      const double ci = i / 50.0;
      const double t = fresnel_transmittance(ci, eta);
      CHECK(t >= 0.0);
      CHECK(t <= 1.0 + 1e-15);
      // Reciprocity: crossing back along the refracted ray transmits the same fraction.
      const double ct = std::sqrt(1.0 - (1.0 - ci * ci) / (eta * eta));
      CHECK(fresnel_transmittance(ct, 1.0 / eta) == Approx(t).epsilon(1e-12));
    }
  }
  // From inside glass beyond the critical angle (sin > 1/1.5) nothing leaves.
  CHECK(fresnel_transmittance(std::cos(0.8), 1.0 / 1.5) == 0.0);
  CHECK(fresnel_transmittance(std::cos(0.7), 1.0 / 1.5) > 0.0);
}

TEST_CASE("Refraction obeys Snell's law, stays in the plane of incidence and enters the surface", "[null]") {
  const Dir3 n = test::normalize({0.2, 0.9, -0.3});
  for (const double eta : {1.0, 1.3, 1.5, 2.4})
    for (const Dir3 w : test::test_directions(200)) {
      if (test::dot(w, n) >= -1e-6) continue;  // arriving from outside only
      const auto t = refract(w, n, eta);
      REQUIRE(t.has_value());
      CHECK(test::dot(*t, *t) == Approx(1.0).epsilon(1e-13));
      CHECK(test::dot(*t, n) < 0.0);
      const double sin_i = std::sqrt(std::fmax(0.0, 1.0 - test::dot(w, n) * test::dot(w, n)));
      const double sin_t = std::sqrt(std::fmax(0.0, 1.0 - test::dot(*t, n) * test::dot(*t, n)));
      CHECK(sin_i == Approx(eta * sin_t).margin(1e-12));
      // Coplanar: (w x n) . t = 0.
      const Dir3 c{w.y * n.z - w.z * n.y, w.z * n.x - w.x * n.z, w.x * n.y - w.y * n.x};
      CHECK(std::fabs(test::dot(c, *t)) < 1e-12);
      if (eta == 1.0) CHECK(test::dot(*t, w) == Approx(1.0).epsilon(1e-13));
    }
  CHECK_FALSE(refract(test::normalize({1.0, -0.1, 0.0}), {0, 1, 0}, 1.0 / 1.5).has_value());
}

TEST_CASE("A virtual point light is (1/pi) T Phi max(0, wt.w) on SH: flux T Phi, coefficients by quadrature", "[null]") {
  for (const Dir3 wt : test::test_directions(100)) {
    const Sh2 c = vpl_sh(2.5, 0.9, wt);
    CHECK(sh2_flux(c) == Approx(2.5 * 0.9).epsilon(1e-14));
    const auto rule = test::sphere_rule(wt, 8, 16, true);
    Sh2 q{};
    for (const auto& r : rule)
      for (int k = 0; k < 4; ++k) q[k] += r.weight * (2.5 * 0.9 / kPi) * test::dot(wt, r.w) * sh2_basis(r.w)[k];
    for (int k = 0; k < 4; ++k) CHECK(c[k] == Approx(q[k]).margin(1e-13));
  }
}

TEST_CASE("Injecting a lit square adds T Phi per texel to the cells that hold them", "[null]") {
  // A spot light above the plane y = 0.5 of a 4^3 grid of 0.25 cells, the plane's normal +y.
  LpvGrid g({4, 4, 4});
  const Dir3 light{0.5, 2.0, 0.5};
  const double eta = 1.4;
  std::vector<RsmTexel> texels;
  double expected_flux = 0.0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const Dir3 p{(i + 0.5) / 16.0, 0.55, (j + 0.5) / 16.0};
      texels.push_back({p, {0, 1, 0}, 0.01 * (1 + i)});
      const double l = std::sqrt((p.x - light.x) * (p.x - light.x) + (p.y - light.y) * (p.y - light.y) +
                                 (p.z - light.z) * (p.z - light.z));
      expected_flux += 0.01 * (1 + i) * fresnel_transmittance((light.y - p.y) / l, eta);
    }
  texels.push_back({{5.0, 0.5, 0.5}, {0, 1, 0}, 1.0});   // outside the grid
  texels.push_back({{0.5, 0.55, 0.5}, {0, -1, 0}, 1.0});  // lit from behind
  const auto st = inject_point_light(g, {{0, 0, 0}, 0.25}, light, eta, texels);
  REQUIRE(st.ok());
  CHECK(st->injected == 256);
  CHECK(st->outside_grid == 1);
  CHECK(st->facing_away == 1);
  CHECK(2.0 * std::sqrt(kPi) * g.sum_c0() == Approx(expected_flux).epsilon(1e-6));
  // Every texel lies in cell row y = 2; the refracted lobes point down (-y): c1-1 < 0 there.
  for (std::uint32_t z = 0; z < 4; ++z)
    for (std::uint32_t x = 0; x < 4; ++x) {
      CHECK(g.at(0, x, 2, z) > 0.0f);
      CHECK(g.at(1, x, 2, z) < 0.0f);
      CHECK(g.at(0, x, 1, z) == 0.0f);
    }
}

TEST_CASE("Bad injection input fails naming the texel and leaves the grid untouched", "[null]") {
  LpvGrid g({2, 2, 2});
  std::vector<RsmTexel> texels = {{{0.5, 0.5, 0.5}, {0, 1, 0}, 1.0}, {{0.5, 0.5, 0.5}, {0, 2, 0}, 1.0}};
  auto st = inject_point_light(g, {{0, 0, 0}, 1.0}, {0.5, 3, 0.5}, 1.3, texels);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().message.find("texels[1]: normal") != std::string::npos);
  CHECK(g.sum_c0() == 0.0);
  texels[1] = {{0.5, std::nan(""), 0.5}, {0, 1, 0}, 1.0};
  CHECK_FALSE(inject_point_light(g, {{0, 0, 0}, 1.0}, {0.5, 3, 0.5}, 1.3, texels).ok());
  texels.pop_back();
  CHECK(inject_point_light(g, {{0, 0, 0}, 1.0}, {0.5, 3, 0.5}, 0.0, texels).error().message.find("eta") !=
        std::string::npos);
  CHECK(inject_point_light(g, {{0, 0, 0}, 0.0}, {0.5, 3, 0.5}, 1.3, texels).error().message.find("cell_size") !=
        std::string::npos);
  CHECK(g.sum_c0() == 0.0);
}

TEST_CASE("Degenerate texels: at the light, on the grid's far faces, at grazing incidence", "[null]") {
  LpvGrid g({2, 2, 2});
  const Dir3 light{0.5, 0.5, 0.5};
  const std::vector<RsmTexel> texels = {
      {{0.5, 0.5, 0.5}, {0, 1, 0}, 1.0},  // at the light: no direction to arrive from
      {{2.0, 0.5, 0.5}, {0, 1, 0}, 1.0},  // x = 2 is past the last cell [1, 2)
      {{0.0, 0.0, 0.0}, {0, 0, 1}, 1.0},  // the grid's first corner is inside
      {{1.5, 0.5, 0.5}, {0, 1, 0}, 1.0},  // light arrives exactly along the tangent plane
  };
  const auto st = inject_point_light(g, {{0, 0, 0}, 1.0}, light, 1.5, texels);
  REQUIRE(st.ok());
  CHECK(st->outside_grid == 1);
  CHECK(st->facing_away == 2);
  CHECK(st->injected == 1);
  // The corner texel sees the light at cos_i = 0.5 / |(0.5, 0.5, 0.5)|: flux T Phi lands in cell (0, 0, 0).
  const double ci = 0.5 / std::sqrt(0.75);
  CHECK(2.0 * std::sqrt(kPi) * static_cast<double>(g.at(0, 0, 0, 0)) ==
        Approx(fresnel_transmittance(ci, 1.5)).epsilon(1e-6));
}

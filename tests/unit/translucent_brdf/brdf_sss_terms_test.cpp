// The Eq. 4 terms: Fresnel against the exact diffuse reflectance in the reference file, Snell's law,
// the single-scattering path length against plane geometry, closed forms of the Phong lobe,
// Beer-Lambert in Lcr, the Lsm estimator's zero variance when sampled in proportion to Rd, input checks.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <random>
#include <vector>

#include "brume/math/gauss_legendre.hpp"
#include "brume/test/reference_data.hpp"
#include "brume/translucent_brdf/brdf_sss_terms.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"

using namespace brume;
using namespace brume::translucent_brdf;

namespace {
constexpr double kPi = 3.14159265358979323846;
const glm::dvec3 kUp{0.0, 0.0, 1.0};
glm::dvec3 dir_at(double theta, double phi = 0.0) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
}  // namespace

TEST_CASE("Fresnel: normal-incidence closed form, grazing total, none at eta = 1", "[null][translucent_brdf]") {
  for (double eta : {1.0, 1.3, 1.5, 2.0, 3.0}) {
    INFO("eta = " << eta);
    const double r0 = (eta - 1.0) * (eta - 1.0) / ((eta + 1.0) * (eta + 1.0));
    CHECK(fresnel_reflectance(eta, 1.0) == Approx(r0).margin(1e-15));
    CHECK(fresnel_reflectance(eta, 0.0) == Approx(1.0).epsilon(1e-12));
    for (double c = 0.05; c <= 1.0; c += 0.05) {
      const double r = fresnel_reflectance(eta, c);
      CHECK(r >= 0.0);
      CHECK(r <= 1.0);
      if (eta == 1.0) CHECK(r == Approx(0.0).margin(1e-15));
      CHECK(fresnel_transmittance(eta, c) == Approx(1.0 - r).margin(1e-15));
    }
  }
}

TEST_CASE("Fresnel's hemispherical average equals the file's exact external diffuse reflectance", "[null][translucent_brdf]") {
  const nlohmann::json ref = brume::test::load_reference("dipole.json");
  const math::GaussLegendreRule gl = math::gauss_legendre_rule(40);
  for (const auto& [eta, v] : ref.at("Fdr_fit_vs_exact").items()) {
    INFO("eta = " << eta);
    const double e = std::stod(eta);
    // Fdr_ext = 2 integral_0^1 R(mu) mu dmu: 8 panels of 40 nodes, R is smooth on [0, 1] from outside.
    double sum = 0.0;
    for (int p = 0; p < 8; ++p)
      for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
        const double mu = (p + 0.5 * (gl.nodes[i] + 1.0)) / 8.0;
        sum += 2.0 * fresnel_reflectance(e, mu) * mu * gl.weights[i] / 16.0;
      }
    CHECK(sum == Approx(v.at("exact_external").get<double>()).epsilon(1e-10));
  }
}

TEST_CASE("refract_inward obeys Snell's law and points into the medium", "[null][translucent_brdf]") {
  for (double eta : {1.0, 1.3, 2.5})
    for (double th = 0.0; th < 1.5707; th += 0.1)
      for (double phi : {0.0, 1.0, 4.0}) {
        const glm::dvec3 w = dir_at(th, phi);
        const glm::dvec3 t = refract_inward(w, kUp, eta);
        CHECK(glm::length(t) == Approx(1.0).epsilon(1e-14));
        CHECK(glm::dot(t, kUp) <= 0.0);
        const double sin_t = std::hypot(t.x, t.y);
        CHECK(sin_t == Approx(std::sin(th) / eta).margin(1e-14));
        // The tangential part keeps the direction the light travels in (-w's).
        CHECK(t.x * w.x + t.y * w.y <= 1e-15);
      }
}

TEST_CASE("The single-scattering path length is the depth where the refracted paths meet", "[null][translucent_brdf]") {
  // Eye straight above xo: the outgoing path is the vertical through xo. Light at theta from the
  // -x side enters at xi = (-x, 0, 0) and refracts to theta_t: it crosses the vertical at depth
  // x / tan(theta_t) (plane geometry), the length along the outgoing path.
  const glm::dvec3 xo{0.0, 0.0, 0.0};
  for (double eta : {1.0, 1.3, 1.5})
    for (double th : {0.2, 0.7, 1.2})
      for (double x : {0.01, 0.5, 3.0}) {
        INFO("eta " << eta << " theta " << th << " x " << x);
        const glm::dvec3 to_light = dir_at(th, kPi);  // light is on the -x side
        const double tan_t = std::tan(std::asin(std::sin(th) / eta));
        const double s = single_scatter_path_length(xo, kUp, {-x, 0.0, 0.0}, to_light, kUp, eta);
        CHECK(s == Approx(x / tan_t).epsilon(1e-12));
      }
  // Entering at xo itself: the paths meet at xo.
  CHECK(single_scatter_path_length(xo, dir_at(0.3), xo, dir_at(0.9, 2.0), kUp, 1.3) == Approx(0.0).margin(1e-15));
  // Light entering on the far side travels away from the outgoing path: they meet above the surface, s = 0.
  CHECK(single_scatter_path_length(xo, kUp, {1.0, 0.0, 0.0}, dir_at(0.7, kPi), kUp, 1.3) == 0.0);
  // Parallel paths (light and eye both normal): the nearest point of the outgoing path to xi.
  CHECK(single_scatter_path_length(xo, kUp, {0.5, 0.0, 0.0}, kUp, kUp, 1.3) == Approx(0.0).margin(1e-15));
}

TEST_CASE("Phong terms: closed forms, nothing from a light below the surface", "[null][translucent_brdf]") {
  const PhongParams p{0.6, 0.3, 0.1, 20.0};
  REQUIRE(validate(p).ok());
  // Light at 60 degrees, eye at its mirror direction: N.L = 1/2, H = N.
  const PhongTerms t = phong_terms(p, kUp, dir_at(kPi / 3.0, kPi), dir_at(kPi / 3.0), 2.0, 0.5);
  CHECK(t.ld == Approx(0.6 * 0.5 * 2.0));
  CHECK(t.ls == Approx(0.3 * 0.5 * 2.0));
  CHECK(t.la == Approx(0.1 * 0.5));
  CHECK(t.sum() == Approx(t.ld + t.ls + t.la));
  // Eye at the light (H at 60 degrees off N): (1/2)^20 of the specular peak.
  const PhongTerms back = phong_terms(p, kUp, dir_at(kPi / 3.0), dir_at(kPi / 3.0), 2.0, 0.0);
  CHECK(back.ls == Approx(0.3 * std::pow(0.5, 20.0) * 0.5 * 2.0));
  const PhongTerms below = phong_terms(p, kUp, kUp, dir_at(2.0), 2.0, 0.5);
  CHECK(below.ld == 0.0);
  CHECK(below.ls == 0.0);
  CHECK(below.la == Approx(0.05));
}

TEST_CASE("Lss of Eq. 7 falls as e^{-sigma_tc s}; the gather is linear in its samples", "[null][translucent_brdf]") {
  const SingleScatterMedium med = single_scatter_medium({1.2, 0.3, 1.3}, 0.5);
  CHECK(med.sigma_s == Approx(2.4));
  CHECK(med.sigma_t == Approx(2.7));
  // Normal incidence and exit: sigma_tc = 2 sigma_t.
  CHECK(combined_extinction(med, 1.0, 1.0) == Approx(5.4));
  const double l0 = lss_from_brdf(med, 5.4, 0.0, 1.5);
  CHECK(l0 == Approx(2.0 * 2.4 * (2.4 / 2.7) * 1.5));
  CHECK(lss_from_brdf(med, 5.4, 0.7, 1.5) / l0 == Approx(std::exp(-5.4 * 0.7)).epsilon(1e-14));
  // Grazing refraction (infinite sigma_tc) at s = 0 is the point itself, not NaN.
  CHECK(lss_from_brdf(med, std::numeric_limits<double>::infinity(), 0.0, 1.0) == Approx(2.0 * 2.4 * 2.4 / 2.7));
  const std::vector<SingleScatterSample> a = {{0.1, 5.4, 1.0, 0.9, 0.5}, {0.4, 6.0, 2.0, 0.5, 0.25}};
  const double tau = 4.0;
  const double expect = 0.5 * lss_from_brdf(med, 5.4, 0.1, 1.0) * std::pow(0.9, tau) +
                        0.25 * lss_from_brdf(med, 6.0, 0.4, 2.0) * std::pow(0.5, tau);
  CHECK(lss_gather(med, a, tau) == Approx(expect).epsilon(1e-14));
  CHECK(lss_gather(med, {}, tau) == 0.0);
  const Result<double> checked = lss_gather_checked(med, a, tau);
  REQUIRE(checked.ok());
  CHECK(*checked == lss_gather(med, a, tau));
}

TEST_CASE("Lsm on a uniformly lit plane, sampled in proportion to Rd, is Ft Rd_total E / pi for any N", "[null][translucent_brdf]") {
  // Importance sampling with a density proportional to the integrand has zero variance: each
  // sample's Rd / pdf is Rd_total exactly. This holds only if dipole_area_pdf is Rd / Rd_total.
  for (const DipoleMaterial& m : {DipoleMaterial{2.29, 0.003, 1.3}, DipoleMaterial{0.18, 1.45, 1.3}}) {
    const DipoleCoefficients c = dipole_coefficients(m);
    std::mt19937_64 g(3);
    for (int n : {1, 7, 256}) {
      std::vector<IrradianceSample> s;
      for (int i = 0; i < n; ++i) {
        const double r = dipole_sample_radius(c, static_cast<double>(g() >> 11) * 0x1.0p-53);
        s.push_back({r, 2.0, dipole_area_pdf(c, r)});
      }
      const double expect = fresnel_transmittance(m.eta, 0.8) / kPi * dipole_rd_total(c) * 2.0;
      CHECK(lsm_estimate(c, m.eta, 0.8, s) == Approx(expect).epsilon(1e-12));
    }
  }
}

TEST_CASE("Lcr: Beer-Lambert through the thickness, Fresnel at both faces", "[null][translucent_brdf]") {
  const DipoleMaterial m{1.0, 0.25, 1.5};
  const double r0 = 0.04;  // ((1.5 - 1) / (1.5 + 1))^2
  CHECK(lcr_term(m, 1.0, 1.0, 0.0, kPi) == Approx((1.0 - r0) * (1.0 - r0)).epsilon(1e-14));
  CHECK(lcr_term(m, 0.6, 0.8, 2.0, 1.0) / lcr_term(m, 0.6, 0.8, 0.5, 1.0) == Approx(std::exp(-1.25 * 1.5)).epsilon(1e-13));
  // Reciprocity: swapping the two faces' cosines changes nothing.
  CHECK(lcr_term(m, 0.3, 0.9, 1.0, 1.0) == Approx(lcr_term(m, 0.9, 0.3, 1.0, 1.0)).epsilon(1e-15));
  CHECK(lcr_term(m, 0.0, 0.9, 1.0, 1.0) == 0.0);
}

TEST_CASE("Eq. 4 with the default weights is the plain sum; each weight scales its term", "[null][translucent_brdf]") {
  BrdfSssTerms t;
  t.phong = {0.1, 0.2, 0.3};
  t.lss = 0.05;
  t.lsm = 0.4;
  t.lcr = 0.02;
  CHECK(combine_terms(BrdfSssWeights{}, t) == Approx(0.6 + 0.05 + 0.4 + 0.02));
  CHECK(combine_terms({2.0, 1.0, 0.0, 1.0, 1.0}, t) == Approx(1.2 + 0.45));
  CHECK(combine_terms({1.0, 0.5, 1.0, 4.0, 0.0}, t) == Approx(0.6 + 0.5 * 0.2 + 0.02));
}

TEST_CASE("Bad term input is an error naming the field", "[null][translucent_brdf]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BrdfSssWeights w;
  w.lambda_m = -1.0;
  REQUIRE_FALSE(validate(w).ok());
  CHECK_THAT(validate(w).error().message, Catch::Contains("lambda_m"));
  CHECK(validate(w).error().code == static_cast<int>(TranslucentBrdfErrc::bad_term_input));
  PhongParams p;
  p.shininess = nan;
  REQUIRE_FALSE(validate(p).ok());
  CHECK_THAT(validate(p).error().message, Catch::Contains("shininess"));
  const DipoleMaterial m{1.0, 0.1, 1.3};
  const IrradianceSample bad_pdf[] = {{0.1, 1.0, 0.0}};
  const Result<double> lsm = lsm_estimate_checked(m, 0.5, bad_pdf);
  REQUIRE_FALSE(lsm.ok());
  CHECK(lsm.error().code == static_cast<int>(TranslucentBrdfErrc::bad_sample));
  CHECK_THAT(lsm.error().message, Catch::Contains("samples[0]") && Catch::Contains("pdf"));
  CHECK_THAT(lsm_estimate_checked(m, 1.5, {}).error().message, Catch::Contains("cos_o"));
  CHECK_THAT(lsm_estimate_checked({1.0, 0.1, 0.5}, 0.5, {}).error().message, Catch::Contains("eta"));
  CHECK_THAT(lcr_term_checked(m, 0.5, 0.5, -1.0, 1.0).error().message, Catch::Contains("thickness"));
  CHECK_THAT(lcr_term_checked(m, 0.5, nan, 1.0, 1.0).error().message, Catch::Contains("cos_back"));
  CHECK_THAT(lcr_term_checked(m, 0.5, 0.5, 1.0, -2.0).error().message, Catch::Contains("back_irradiance"));
  const SingleScatterSample neg[] = {{-0.1, 1.0, 1.0, 1.0, 1.0}};
  CHECK_THAT(lss_gather_checked({1.0, 2.0}, neg, 1.0).error().message, Catch::Contains("samples[0]"));
  CHECK_THAT(lss_gather_checked({3.0, 2.0}, {}, 1.0).error().message, Catch::Contains("sigma_s"));
  CHECK_THAT(lss_gather_checked({1.0, 2.0}, {}, -1.0).error().message, Catch::Contains("tau"));
}

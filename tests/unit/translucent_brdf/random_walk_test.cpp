// The subsurface random walk (tools/subsurface_mc) against exact transport results: Chandrasekhar's
// albedo problem (isotropic, index-matched), the closed-form single-scattering reflectance, the
// sphere's entry reflectance against the exact external diffuse Fresnel reflectance, energy
// balance, determinism; and the H-function solver against its own published and closed-form values.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/math/gauss_legendre.hpp"
#include "brume/subsurface_mc/albedo_problem.hpp"
#include "brume/subsurface_mc/random_walk.hpp"
#include "brume/test/reference_data.hpp"
#include "brume/translucent_brdf/dipole.hpp"

using namespace brume;
using namespace brume::subsurface_mc;

TEST_CASE("H-function: H(0) = 1, Chandrasekhar's H(1) = 2.9078 for conservative scattering, its zeroth moment", "[null][subsurface_mc]") {
  for (double a : {0.3, 0.9, 0.99, 1.0}) CHECK(chandrasekhar_h(a, 0.0) == Approx(1.0).epsilon(1e-12));
  // Chandrasekhar, Radiative Transfer (1950), Table XI: H(1) = 2.90781 for albedo 1.
  CHECK(chandrasekhar_h(1.0, 1.0) == Approx(2.90781).epsilon(2e-5));
  // integral_0^1 H dmu = (2 / albedo)(1 - sqrt(1 - albedo)), a closed form of the H equation.
  const math::GaussLegendreRule gl = math::gauss_legendre_rule(24);
  for (double a : {0.5, 0.9, 0.99}) {
    double h0 = 0.0;
    // In mu = t^2 (H has a mu ln mu term at 0 that a plain rule in mu resolves only to ~1e-7).
    for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
      const double t = 0.5 * (gl.nodes[i] + 1.0);
      h0 += gl.weights[i] * t * chandrasekhar_h(a, t * t);
    }
    CHECK(h0 == Approx(2.0 / a * (1.0 - std::sqrt(1.0 - a))).epsilon(1e-9));
  }
}

TEST_CASE("Random walk, isotropic and index-matched: total and single-scattering reflectance are exact within 4 sigma", "[null][subsurface_mc]") {
  for (double a : {0.5, 0.9, 0.99}) {
    INFO("albedo " << a);
    SlabSettings s;
    s.photons = 20000;
    const Result<SlabResult> r = walk_slab({a, 1.0 - a, 0.0, 1.0}, s);
    REQUIRE(r.ok());
    CHECK(r->lost == 0.0);
    const double want = isotropic_plane_albedo(a, 1.0);
    CHECK(std::fabs(r->reflectance - want) <= 4.0 * r->reflectance_std_error);
    // Single scattering from a normal beam: a/2 integral_0^1 mu / (1 + mu) dmu = (a/2)(1 - ln 2).
    const double single = 0.5 * a * (1.0 - std::log(2.0));
    CHECK(std::fabs(r->reflectance_single - single) <= 4.0 * std::sqrt(single * (1.0 - single) / 20000.0));
    CHECK(r->reflectance + r->absorbed + r->lost == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("Random walk, sphere: entry reflectance is the exact external diffuse Fresnel reflectance; no absorption, no loss", "[null][subsurface_mc]") {
  const nlohmann::json ref = brume::test::load_reference("dipole.json");
  const double fdr_ext = ref.at("Fdr_fit_vs_exact").at("1.3").at("exact_external").get<double>();
  SphereSettings s;
  s.photons = 20000;
  s.radius = 2.0;
  const Result<SphereResult> r = walk_sphere({1.0, 0.0, 0.5, 1.3}, s);
  REQUIRE(r.ok());
  // A uniform beam over the projected disc meets the sphere at cos theta distributed as 2 cos d(cos):
  // the Fresnel share reflected is the cosine-weighted hemispherical average, Fdr_ext.
  CHECK(std::fabs(r->specular - fdr_ext) <= 4.0 * std::sqrt(fdr_ext * (1.0 - fdr_ext) / 20000.0));
  CHECK(r->absorbed == 0.0);
  CHECK(r->lost == 0.0);
  CHECK(r->specular + r->transmitted_out == Approx(1.0).epsilon(1e-15));
  // Exitance integrates back to the flux that left: sum over bins of exitance x area = out x pi R^2.
  double flux = 0.0;
  const double pi = 3.14159265358979323846;
  for (std::uint32_t b = 0; b < s.theta_bins; ++b) {
    const double t0 = pi * b / s.theta_bins, t1 = pi * (b + 1.0) / s.theta_bins;
    flux += r->exitance[b] * 2.0 * pi * s.radius * s.radius * (std::cos(t0) - std::cos(t1));
  }
  CHECK(flux == Approx(r->transmitted_out * pi * s.radius * s.radius).epsilon(1e-12));
  // Two transport mean free paths across with g = 0.5: more light leaves through the far side
  // than comes back through the lit one. An optically thick sphere (40 mean free paths, albedo
  // 0.999) returns most of it on the lit side instead.
  CHECK(r->exitance.back() > r->exitance.front());
  SphereSettings thick = s;
  thick.photons = 2000;
  const Result<SphereResult> t = walk_sphere({20.0, 0.02, 0.0, 1.3}, thick);
  REQUIRE(t.ok());
  CHECK(t->exitance.front() > 10.0 * t->exitance.back());
}

TEST_CASE("Random walk is deterministic per seed", "[null][subsurface_mc]") {
  SlabSettings s;
  s.photons = 3000;
  const Medium m{1.0, 0.05, 0.8, 1.4};
  const SlabResult a = *walk_slab(m, s), b = *walk_slab(m, s);
  CHECK(a.reflectance == b.reflectance);
  CHECK(a.rd_r == b.rd_r);
  s.seed = 2;
  CHECK(walk_slab(m, s)->reflectance != a.reflectance);
}

TEST_CASE("Bad random-walk input is an error naming the field", "[null][subsurface_mc]") {
  SlabSettings s;
  CHECK_THAT(walk_slab({-1.0, 0.1, 0.0, 1.3}, s).error().message, Catch::Contains("sigma_s"));
  CHECK_THAT(walk_slab({1.0, 0.1, 1.0, 1.3}, s).error().message, Catch::Contains("g = 1"));
  CHECK_THAT(walk_slab({1.0, 0.1, 0.0, 0.5}, s).error().message, Catch::Contains("eta"));
  CHECK_THAT(walk_slab({0.0, 0.0, 0.0, 1.3}, s).error().message, Catch::Contains("no medium"));
  s.photons = 0;
  CHECK_THAT(walk_slab({1.0, 0.1, 0.0, 1.3}, s).error().message, Catch::Contains("photons"));
  SphereSettings sp;
  sp.radius = -1.0;
  const Result<SphereResult> bad = walk_sphere({1.0, 0.1, 0.0, 1.3}, sp);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().code == static_cast<int>(SubsurfaceMcErrc::bad_walk));
  CHECK_THAT(bad.error().message, Catch::Contains("radius"));
}

TEST_CASE("The dipole's total reflectance: its known error against exact transport", "[null][subsurface_mc][translucent_brdf]") {
  // Against the exact albedo problem (isotropic, eta = 1) the diffusion dipole under-predicts, the
  // more the lower the albedo: -0.8% at 0.99, -7% at 0.9, -24% at 0.5 (docs/translucent_brdf/random_walk_vs_dipole.md).
  for (double a : {0.3, 0.5, 0.8, 0.9, 0.95, 0.99, 0.999}) {
    INFO("albedo " << a);
    const double exact = isotropic_plane_albedo(a, 1.0);
    const double dip = translucent_brdf::dipole_rd_total(translucent_brdf::DipoleMaterial{a, 1.0 - a, 1.0});
    CHECK(dip < exact);
    if (a >= 0.99) CHECK(dip / exact - 1.0 > -0.01);
    if (a >= 0.9) CHECK(dip / exact - 1.0 > -0.08);
  }
  // With a Fresnel boundary (eta 1.3) and the paper's Sphere, green (alpha' 0.9986): the walk
  // and the dipole agree to the dipole's few percent (1.4% with 1e5 photons; here 4000, 1 sigma ~ 0.7%).
  SlabSettings s;
  s.photons = 4000;
  const Result<SlabResult> w = walk_slab({2.39, 0.0034, 0.0, 1.3}, s);
  REQUIRE(w.ok());
  const double dip = translucent_brdf::dipole_rd_total(translucent_brdf::DipoleMaterial{2.39, 0.0034, 1.3});
  CHECK(std::fabs(dip / w->reflectance - 1.0) < 0.05);
}

// Jensen's dipole against the independent reference file (tests/data/reference/dipole.json), its
// closed-form integrals against quadrature, and its input checks.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "brume/test/reference_data.hpp"
#include "brume/translucent_brdf/dipole.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"
#include "translucent_brdf_test_support.hpp"

using namespace brume;
using namespace brume::translucent_brdf;

namespace {

constexpr double kPi = 3.14159265358979323846;

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

// 2 pi integral_0^R Rd(r) r dr by quadrature: [0, 1e-6 zr] as Rd(0) times the disc (Rd is flat
// there to ~1e-12), the rest in ln r.
double quad_within(const DipoleCoefficients& c, double radius) {
  const double r0 = 1e-6 * c.zr;
  const double head = dipole_rd(c, 0.0) * kPi * r0 * r0;
  return head + quad::integrate_log_r([&](double r) { return 2.0 * kPi * r * dipole_rd(c, r); }, r0, radius);
}

// Materials spanning the valid range: dense and thin, nearly white and nearly black, eta 1..3.
const DipoleMaterial kSweep[] = {
    {1.0, 1.0, 1.0},      {1.0, 1e-4, 1.3},   {1e-3, 1.0, 1.3},  {50.0, 0.5, 1.5},  {0.2, 0.02, 2.0},
    {3.0, 0.3, 3.0},      {7.38, 0.0002, 1.3}, {0.18, 1.45, 1.3}, {1e4, 1e-2, 1.4},  {1e-2, 1e-5, 1.1},
};

}  // namespace

TEST_CASE("The dipole reproduces reference/dipole.json for every material, channel and radius", "[null][translucent_brdf]") {
  const nlohmann::json ref = brume::test::load_reference("dipole.json");
  const auto& radii = ref.at("r_mm");
  int checked = 0;
  for (const auto& [name, channels] : ref.at("materials").items()) {
    for (const auto& [ch, v] : channels.items()) {
      INFO(name << " " << ch);
      const DipoleMaterial m{v.at("sigma_s_prime").get<double>(), v.at("sigma_a").get<double>(), v.at("eta").get<double>()};
      REQUIRE(validate(m).ok());
      const DipoleCoefficients c = dipole_coefficients(m);
      // The file's numbers agree with a second method to ~1e-12; 1e-10 leaves room for the order
      // of operations and still catches any wrong constant or exponent.
      CHECK(rel(c.sigma_t_prime, v.at("sigma_t_prime").get<double>()) < 1e-10);
      CHECK(rel(c.alpha_prime, v.at("alpha_prime").get<double>()) < 1e-10);
      CHECK(rel(c.sigma_tr, v.at("sigma_tr").get<double>()) < 1e-10);
      CHECK(rel(c.fdr, v.at("Fdr").get<double>()) < 1e-10);
      CHECK(rel(c.a, v.at("A").get<double>()) < 1e-10);
      CHECK(rel(c.zr, v.at("zr").get<double>()) < 1e-10);
      CHECK(rel(c.zv, v.at("zv").get<double>()) < 1e-10);
      for (const auto& r : radii) {
        const double rv = r.get<double>();
        std::string key = fmt::format("{}", rv);
        if (key.size() > 2 && key.ends_with(".0")) key.resize(key.size() - 2);
        INFO("r = " << key);
        CHECK(rel(dipole_rd(m, rv), v.at("Rd_r").at(key).get<double>()) < 1e-9);
        ++checked;
      }
      CHECK(rel(dipole_rd_total(m), v.at("Rd_total_closed").get<double>()) < 1e-10);
      // The file's own quadrature of 2 pi integral Rd r dr (a second method, ~1e-6 for the thin
      // channels whose tail it truncated).
      CHECK(rel(dipole_rd_total(m), v.at("Rd_total_numeric_2pi_int_Rd_r_dr").get<double>()) < 1e-5);
    }
  }
  CHECK(checked == 4 * 3 * 7);
}

TEST_CASE("Jensen's Fdr fit stays within 1e-3 of the exact internal diffuse Fresnel reflectance", "[null][translucent_brdf]") {
  const nlohmann::json ref = brume::test::load_reference("dipole.json");
  for (const auto& [eta, v] : ref.at("Fdr_fit_vs_exact").items()) {
    INFO("eta = " << eta);
    const double e = std::stod(eta);
    CHECK(rel(diffuse_fresnel_reflectance(e), v.at("fit").get<double>()) < 1e-12);
    CHECK(std::fabs(diffuse_fresnel_reflectance(e) - v.at("exact_internal").get<double>()) < 1e-3);
  }
}

TEST_CASE("Rd_total and the mass within R equal 2 pi integral Rd r dr by quadrature", "[null][translucent_brdf]") {
  for (const DipoleMaterial& m : kSweep) {
    INFO("sigma_s' = " << m.sigma_s_prime << ", sigma_a = " << m.sigma_a << ", eta = " << m.eta);
    const DipoleCoefficients c = dipole_coefficients(m);
    // Out to where the tail is below 1e-13 of the total: e^{-sigma_tr r} / r decays past 40 / sigma_tr.
    const double far = 40.0 / c.sigma_tr + 1e6 * c.zv;
    const double q = quad_within(c, far);
    // The tail beyond `far` is bounded by (alpha'/2)(zr + zv) e^{-sigma_tr far} / far.
    CHECK(rel(dipole_rd_total(c), q) < 1e-8);
    for (double k : {0.1, 1.0, 3.0, 10.0, 100.0}) {
      const double radius = k * c.zv;
      INFO("R = " << radius);
      CHECK(rel(dipole_rd_within(c, radius), quad_within(c, radius)) < 1e-9);
    }
    CHECK(dipole_rd_within(c, 0.0) == 0.0);
    CHECK(dipole_rd_within(c, std::numeric_limits<double>::infinity()) == dipole_rd_total(c));
  }
}

TEST_CASE("Without absorption every photon comes back: Rd_total = 1", "[null][translucent_brdf]") {
  for (double s : {1e-3, 0.5, 1.0, 2.29, 1e3})
    for (double eta : {1.0, 1.3, 1.5, 3.0}) {
      INFO("sigma_s' = " << s << ", eta = " << eta);
      const DipoleMaterial m{s, 0.0, eta};
      REQUIRE(validate(m).ok());
      CHECK(dipole_rd_total(m) == Approx(1.0).epsilon(1e-15));
      // sigma_tr = 0: Rd(r) falls as the pure 1/r^3 of the two sources, (alpha'/4pi)(zr + zv)/r^3 far out.
      const DipoleCoefficients c = dipole_coefficients(m);
      const double r = 1e4 * c.zv;
      CHECK(dipole_rd(m, r) == Approx((c.zr + c.zv) / (4.0 * kPi * r * r * r)).epsilon(1e-7));
    }
}

TEST_CASE("Without scattering nothing is reflected diffusely", "[null][translucent_brdf]") {
  const DipoleMaterial m{0.0, 0.7, 1.3};
  REQUIRE(validate(m).ok());
  CHECK(dipole_rd_total(m) == 0.0);
  for (double r : {0.0, 0.1, 10.0}) CHECK(dipole_rd(m, r) == 0.0);
  CHECK(dipole_sample_radius(m, 0.5) == 0.0);
}

TEST_CASE("eta = 1: Fdr is the fit's value there, A about 1, and the dipole stays finite", "[null][translucent_brdf]") {
  // The fit is -1.44 + 0.71 + 0.668 + 0.0636 = 0.0016 at eta = 1 (the exact value is 0).
  CHECK(diffuse_fresnel_reflectance(1.0) == Approx(0.0016).epsilon(1e-12));
  const DipoleCoefficients c = dipole_coefficients({1.0, 0.1, 1.0});
  CHECK(c.a == Approx(1.0016 / 0.9984).epsilon(1e-12));
  CHECK(std::isfinite(dipole_rd(c, 0.0)));
  CHECK(dipole_rd_total(c) > 0.0);
  CHECK(dipole_rd_total(c) < 1.0);
}

TEST_CASE("Tiny and huge radii: Rd is Rd(0) at the origin and decays to 0 without NaN", "[null][translucent_brdf]") {
  for (const DipoleMaterial& m : kSweep) {
    const DipoleCoefficients c = dipole_coefficients(m);
    const double rd0 = dipole_rd(c, 0.0);
    CHECK(std::isfinite(rd0));
    CHECK(rd0 > 0.0);
    CHECK(dipole_rd(c, 1e-300) == rd0);
    CHECK(dipole_rd(c, std::numeric_limits<double>::denorm_min()) == rd0);
    CHECK(dipole_rd(c, 1e300) == 0.0);
    CHECK(dipole_rd(c, std::numeric_limits<double>::infinity()) == 0.0);
    // Rd decreases with r (both sources' terms do).
    double prev = rd0;
    for (double k = 1e-3; k < 1e3; k *= 1.7) {
      const double v = dipole_rd(c, k * c.zv);
      CHECK(v <= prev);
      prev = v;
    }
  }
}

TEST_CASE("Bad dipole input is an error naming the parameter", "[null][translucent_brdf]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    DipoleMaterial m;
    const char* names;
  };
  const Case cases[] = {{{-1.0, 0.1, 1.3}, "sigma_s_prime"}, {{nan, 0.1, 1.3}, "sigma_s_prime"},
                        {{inf, 0.1, 1.3}, "sigma_s_prime"},  {{1.0, -0.1, 1.3}, "sigma_a"},
                        {{1.0, nan, 1.3}, "sigma_a"},        {{0.0, 0.0, 1.3}, "sigma_s_prime + sigma_a"},
                        {{1.0, 0.1, 0.99}, "eta"},           {{1.0, 0.1, nan}, "eta"},
                        {{1.0, 0.1, 3.5}, "eta"}};
  for (const Case& k : cases) {
    const Status s = validate(k.m);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().code == static_cast<int>(TranslucentBrdfErrc::bad_material));
    CHECK_THAT(s.error().message, Catch::Contains(k.names));
    const Result<double> rd = dipole_rd_checked(k.m, 1.0);
    REQUIRE_FALSE(rd.ok());
    CHECK(rd.error().code == static_cast<int>(TranslucentBrdfErrc::bad_material));
  }
  const DipoleMaterial good{1.0, 0.1, 1.3};
  for (double r : {-1.0, -1e-300, nan}) {
    const Result<double> rd = dipole_rd_checked(good, r);
    REQUIRE_FALSE(rd.ok());
    CHECK(rd.error().code == static_cast<int>(TranslucentBrdfErrc::bad_radius));
    CHECK_THAT(rd.error().message, Catch::Contains("r = "));
  }
  CHECK(dipole_rd_checked(good, 0.0).ok());
  CHECK(dipole_rd_checked(good, inf).ok());
  for (double u : {-0.1, 1.0, 1.5, nan}) {
    const Result<double> r = dipole_sample_radius_checked(good, u);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == static_cast<int>(TranslucentBrdfErrc::bad_sample));
    CHECK_THAT(r.error().message, Catch::Contains("u = "));
  }
}

TEST_CASE("The catalogue's codes lie in the translucent_brdf row", "[null][translucent_brdf]") {
  const auto& cat = catalogue_of<TranslucentBrdfErrc>();
  CHECK(cat.library == ErrorLibrary::translucent_brdf);
  for (const ErrorEntry& e : cat.entries) {
    CHECK(e.code >= 5400);
    CHECK(e.code <= 5499);
  }
  CHECK(error_name(TranslucentBrdfErrc::bad_material) == "bad_material");
}

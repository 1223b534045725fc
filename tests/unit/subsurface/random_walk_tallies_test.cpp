// The random walk's radiance-cone, per-bin single-scattering and standard-error tallies, and its
// threads: the cone tally against the exact angular distribution of the albedo problem
// (Chandrasekhar's diffuse reflection law), the single-scattering cone against its closed form,
// per-bin sums against the totals, bit-identical results for any thread count.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/math/gauss_legendre.hpp"
#include "brume/subsurface_mc/albedo_problem.hpp"
#include "brume/subsurface_mc/random_walk.hpp"

using namespace brume;
using namespace brume::subsurface_mc;

namespace {

// Isotropic scattering of albedo a in a semi-infinite, index-matched medium lit at normal incidence
// reflects I(mu) = (a F / 4) H(mu) H(1) / (mu + 1) per unit incident pi F (Chandrasekhar 1950,
// ch. IV). pi times its mean radiance over exit cosines [c, 1], per unit entering flux, is
// (2 / (1 - c^2)) integral_c^1 (a / 4) H(mu) H(1) mu / (mu + 1) dmu.
double exact_cone_reflectance(double a, double c) {
  const math::GaussLegendreRule gl = math::gauss_legendre_rule(32);
  double sum = 0.0;
  for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
    const double mu = c + (1.0 - c) * 0.5 * (gl.nodes[i] + 1.0);
    sum += 0.5 * (1.0 - c) * gl.weights[i] * chandrasekhar_h(a, mu) * mu / (mu + 1.0);
  }
  return 2.0 / (1.0 - c * c) * 0.25 * a * chandrasekhar_h(a, 1.0) * sum;
}

}  // namespace

TEST_CASE("Random walk cone tally: the albedo problem's exact exit radiance near the normal, within 4 sigma",
          "[null][subsurface_mc]") {
  // Cones from 25 to 75 deg; albedo 0.5 .. 0.99 (the exit is far from Lambertian at low albedo).
  for (const double a : {0.5, 0.9, 0.99})
    for (const double deg : {25.0, 45.0, 75.0}) {
      INFO("albedo " << a << ", cone " << deg << " deg");
      SlabSettings s;
      s.photons = 20000;
      s.exit_cone_cos = std::cos(deg * 3.14159265358979323846 / 180.0);
      const SlabResult r = *walk_slab({a, 1.0 - a, 0.0, 1.0}, s);
      CHECK(std::fabs(r.reflectance_cone - exact_cone_reflectance(a, s.exit_cone_cos)) <= 4.0 * r.reflectance_cone_std_error);
      // Single scattering: I1(mu) = (a F / 4) / (mu + 1), so the cone's pi L is
      // (a / (2 (1 - c^2))) ((1 - c) - ln(2 / (1 + c))).
      const double c = s.exit_cone_cos;
      const double single = a / (2.0 * (1.0 - c * c)) * ((1.0 - c) - std::log(2.0 / (1.0 + c)));
      const double share = 1.0 - c * c, p = single * share;
      CHECK(std::fabs(r.reflectance_cone_single - single) <= 4.0 * std::sqrt(p * (1.0 - p) / 20000.0) / share);
    }
}

TEST_CASE("Random walk sphere tallies: per-bin single scattering and cone within the totals; errors from the counts",
          "[null][subsurface_mc]") {
  SphereSettings s;
  s.photons = 20000;
  s.radius = 2.0;
  const Medium m{2.0, 0.05, 0.0, 1.4};
  const SphereResult r = *walk_sphere(m, s);
  const double pi = 3.14159265358979323846;
  double flux = 0.0;
  for (std::uint32_t b = 0; b < s.theta_bins; ++b) {
    CHECK(r.exitance_single[b] <= r.exitance[b]);
    CHECK(r.exitance_cone_single[b] <= r.exitance_cone[b]);
    // The cone holds a share of the exits no larger than all of them: cone count <= bin count.
    CHECK(r.exitance_cone[b] * (1.0 - s.exit_cone_cos * s.exit_cone_cos) <= r.exitance[b] * (1.0 + 1e-12));
    CHECK(r.exitance_std_error[b] >= 0.0);
    flux += r.exitance[b] * 2.0 * pi * s.radius * s.radius * (std::cos(pi * b / s.theta_bins) - std::cos(pi * (b + 1.0) / s.theta_bins));
  }
  CHECK(flux == Approx(r.transmitted_out * pi * s.radius * s.radius).epsilon(1e-12));
  CHECK(r.exitance_single.front() > 0.0);
  // One standard error of a binomial bin count: sqrt(p (1 - p) / N) scaled like the exitance.
  const double scale0 = pi * s.radius * s.radius / (2.0 * pi * s.radius * s.radius * (1.0 - std::cos(pi / s.theta_bins)));
  const double p0 = r.exitance[0] / scale0;
  CHECK(r.exitance_std_error[0] == Approx(std::sqrt(p0 * (1.0 - p0) / 20000.0) * scale0).epsilon(1e-12));
}

TEST_CASE("Random walk results are bit-identical for 1, 2 and 5 threads", "[null][subsurface_mc]") {
  const Medium m{1.5, 0.02, 0.3, 1.3};
  SphereSettings s;
  s.photons = 3001;
  const SphereResult one = *walk_sphere(m, s);
  SlabSettings sl;
  sl.photons = 3001;
  const SlabResult slab_one = *walk_slab(m, sl);
  for (const std::uint32_t t : {2u, 5u}) {
    s.threads = t;
    sl.threads = t;
    const SphereResult many = *walk_sphere(m, s);
    CHECK(many.exitance == one.exitance);
    CHECK(many.exitance_cone == one.exitance_cone);
    CHECK(many.exitance_single == one.exitance_single);
    CHECK(many.specular == one.specular);
    const SlabResult slab_many = *walk_slab(m, sl);
    CHECK(slab_many.reflectance == slab_one.reflectance);
    CHECK(slab_many.reflectance_cone == slab_one.reflectance_cone);
    CHECK(slab_many.rd_r == slab_one.rd_r);
  }
}

TEST_CASE("Random walk: bad thread count or exit cone is an error naming the field", "[null][subsurface_mc]") {
  SlabSettings s;
  s.threads = 0;
  CHECK_THAT(walk_slab({1.0, 0.1, 0.0, 1.3}, s).error().message, Catch::Contains("threads"));
  s.threads = 1;
  s.exit_cone_cos = 1.0;
  CHECK_THAT(walk_slab({1.0, 0.1, 0.0, 1.3}, s).error().message, Catch::Contains("exit_cone_cos"));
  SphereSettings sp;
  sp.threads = 300;
  CHECK_THAT(walk_sphere({1.0, 0.1, 0.0, 1.3}, sp).error().message, Catch::Contains("threads"));
  sp.threads = 1;
  sp.exit_cone_cos = 0.0;
  CHECK_THAT(walk_sphere({1.0, 0.1, 0.0, 1.3}, sp).error().message, Catch::Contains("exit_cone_cos"));
}

// Seeded rng: a seed reproduces its stream, different seeds differ, uniform() has the moments of U[0,1).
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/math/rng.hpp"

TEST_CASE("Rng is reproducible per seed and uniform in [0, 1)", "[null]") {
  brume::math::Rng a(42), b(42), c(43);
  bool all_same = true, any_diff_c = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    all_same = all_same && x == b.next_u64();
    any_diff_c = any_diff_c || x != c.next_u64();
  }
  CHECK(all_same);
  CHECK(any_diff_c);
  // Mean 1/2 and variance 1/12: with n = 1e5, the standard error of the mean is 9e-4; 5 sigma = 4.6e-3.
  brume::math::Rng r(7);
  const int n = 100000;
  double s = 0.0, s2 = 0.0, lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    s += u;
    s2 += u * u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  CHECK(std::abs(s / n - 0.5) < 4.6e-3);
  CHECK(std::abs(s2 / n - s / n * s / n - 1.0 / 12.0) < 2e-3);
  CHECK(lo >= 0.0);
  CHECK(hi < 1.0);
}

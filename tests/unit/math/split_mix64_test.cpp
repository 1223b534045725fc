// SplitMix64 against the published test vectors of Steele, Lea & Flood's generator (Vigna's
// splitmix64.c), and the ranges of its float and double draws.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/math/split_mix64.hpp"

using brume::math::SplitMix64;

TEST_CASE("SplitMix64 reproduces the reference implementation's streams", "[null]") {
  SplitMix64 zero(0);
  CHECK(zero.next() == 0xE220A8397B1DCDAFull);
  CHECK(zero.next() == 0x6E789E6AA1B965F4ull);
  CHECK(zero.next() == 0x06C45D188009454Full);
  SplitMix64 r(1234567);
  CHECK(r.next() == 6457827717110365317ull);
  CHECK(r.next() == 3203168211198807973ull);
  CHECK(r.next() == 9817491932198370423ull);
  // Usable at compile time (procedural tables can be constexpr).
  static_assert([] {
    SplitMix64 c(0);
    return c.next();
  }() == 0xE220A8397B1DCDAFull);
  // The finaliser fixes 0 and is what next() applies to the advanced state.
  CHECK(SplitMix64::mix(0) == 0);
  CHECK(SplitMix64::mix(0x9E3779B97F4A7C15ull) == 0xE220A8397B1DCDAFull);
}

TEST_CASE("SplitMix64 draws lie in [0, 1) on their exact grids, with the mean of a uniform", "[null]") {
  SplitMix64 r(42);
  double sum = 0.0;
  constexpr int kN = 100000;
  for (int i = 0; i < kN; ++i) {
    const float f = r.uniform();
    REQUIRE((f >= 0.0f && f < 1.0f));
    const float scaled = f * 16777216.0f;  // 24 random bits: an integer on the float grid
    REQUIRE(scaled == std::floor(scaled));
    const double d = r.uniform_double();
    REQUIRE((d >= 0.0 && d < 1.0));
    sum += d;
    const float u = r.uniform(-2.0f, 3.0f);
    REQUIRE((u >= -2.0f && u < 3.0f));
  }
  // Mean of U(0,1) is 1/2 with standard error 1/sqrt(12 N) = 9.1e-4: 5 sigma.
  CHECK(std::abs(sum / kN - 0.5) < 5 * 9.1e-4);
}

// Half-float conversion and KernelImage conversions against values whose binary16 encodings are known by hand.
#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include "brume/rhi/cpu_kernel.hpp"

using namespace brume::rhi;

TEST_CASE("binary16 encodings of exactly representable values", "[null][rhi]") {
  // IEEE 754: 1.0 = 0x3c00, -2.0 = 0xc000, 65504 (largest finite) = 0x7bff, 2^-14 (smallest
  // normal) = 0x0400, 2^-24 (smallest subnormal) = 0x0001, 0.5 = 0x3800.
  CHECK(float_to_half(1.0f) == 0x3c00);
  CHECK(float_to_half(-2.0f) == 0xc000);
  CHECK(float_to_half(65504.0f) == 0x7bff);
  CHECK(float_to_half(std::ldexp(1.0f, -14)) == 0x0400);
  CHECK(float_to_half(std::ldexp(1.0f, -24)) == 0x0001);
  CHECK(float_to_half(0.5f) == 0x3800);
  CHECK(float_to_half(std::numeric_limits<float>::infinity()) == 0x7c00);
  CHECK(float_to_half(1e6f) == 0x7c00);  // overflow rounds to infinity
  CHECK(half_to_float(0x3c00) == 1.0f);
  CHECK(half_to_float(0x0001) == std::ldexp(1.0f, -24));
  CHECK(std::isnan(half_to_float(float_to_half(std::numeric_limits<float>::quiet_NaN()))));
}

TEST_CASE("binary16 rounds to nearest, ties to even", "[null][rhi]") {
  // Between 1.0 (0x3c00) and the next half 1 + 2^-10 (0x3c01), the midpoint 1 + 2^-11 is a tie:
  // it goes to the even mantissa 0x3c00; just above the midpoint goes up.
  CHECK(float_to_half(1.0f + std::ldexp(1.0f, -11)) == 0x3c00);
  CHECK(float_to_half(1.0f + std::ldexp(1.0f, -11) + std::ldexp(1.0f, -20)) == 0x3c01);
  // 1 + 3*2^-11 is the tie between 0x3c01 and 0x3c02: even is 0x3c02.
  CHECK(float_to_half(1.0f + 3.0f * std::ldexp(1.0f, -11)) == 0x3c02);
  // 65520 is the tie between 65504 and 2^16 (overflow): even goes to infinity.
  CHECK(float_to_half(65519.0f) == 0x7bff);
  CHECK(float_to_half(65520.0f) == 0x7c00);
}

TEST_CASE("Every binary16 value survives half -> float -> half", "[null][rhi]") {
  // float holds every half exactly, so the round trip must be the identity (NaNs stay NaN).
  std::size_t bad = 0;
  for (std::uint32_t h = 0; h < 0x10000; ++h) {
    const auto v = static_cast<std::uint16_t>(h);
    const float f = half_to_float(v);
    if (std::isnan(f)) {
      bad += !std::isnan(half_to_float(float_to_half(f)));
      continue;
    }
    bad += float_to_half(f) != v;
  }
  CHECK(bad == 0);
}

TEST_CASE("KernelImage load/store: unorm8 rounds to nearest, missing channels read (0, 0, 0, 1)", "[null][rhi]") {
  std::vector<std::byte> mem(2 * 2);
  KernelImage img{Format::rg8, 2, 1, 1, mem};
  img.store(1, 0, 0, {0.5f, 2.0f, 9.0f, 9.0f});  // 0.5*255 = 127.5 -> 128; 2.0 clamps to 1 -> 255
  CHECK(std::to_integer<int>(mem[2]) == 128);
  CHECK(std::to_integer<int>(mem[3]) == 255);
  const auto v = img.load(1, 0, 0);
  CHECK(v[0] == 128.0f / 255.0f);
  CHECK(v[1] == 1.0f);
  CHECK(v[2] == 0.0f);
  CHECK(v[3] == 1.0f);
}

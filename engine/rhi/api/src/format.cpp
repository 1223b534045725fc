// Texel format properties, binary16 conversion and KernelImage's converting load/store.
#include <bit>
#include <cmath>
#include <cstring>

#include "brume/rhi/cpu_kernel.hpp"
#include "brume/rhi/format.hpp"

namespace brume::rhi {

std::string_view to_string(Format f) {
  switch (f) {
    case Format::undefined: return "undefined";
    case Format::r8: return "r8";
    case Format::rg8: return "rg8";
    case Format::rgba8: return "rgba8";
    case Format::r16f: return "r16f";
    case Format::rg16f: return "rg16f";
    case Format::rgba16f: return "rgba16f";
    case Format::r32f: return "r32f";
    case Format::rg32f: return "rg32f";
    case Format::rgba32f: return "rgba32f";
    case Format::r32ui: return "r32ui";
    case Format::depth24: return "depth24";
    case Format::depth32f: return "depth32f";
  }
  return "invalid";
}

std::uint32_t channel_count(Format f) {
  switch (f) {
    case Format::r8: case Format::r16f: case Format::r32f: case Format::r32ui:
    case Format::depth24: case Format::depth32f: return 1;
    case Format::rg8: case Format::rg16f: case Format::rg32f: return 2;
    case Format::rgba8: case Format::rgba16f: case Format::rgba32f: return 4;
    case Format::undefined: return 0;
  }
  return 0;
}

std::uint32_t texel_size(Format f) {
  switch (f) {
    case Format::r8: case Format::rg8: case Format::rgba8: return channel_count(f);
    case Format::r16f: case Format::rg16f: case Format::rgba16f: return 2 * channel_count(f);
    case Format::r32f: case Format::rg32f: case Format::rgba32f: return 4 * channel_count(f);
    case Format::r32ui: case Format::depth24: case Format::depth32f: return 4;
    case Format::undefined: return 0;
  }
  return 0;
}

bool is_depth(Format f) { return f == Format::depth24 || f == Format::depth32f; }
bool is_integer(Format f) { return f == Format::r32ui; }
bool is_float16(Format f) { return f == Format::r16f || f == Format::rg16f || f == Format::rgba16f; }

std::uint16_t float_to_half(float f) {
  const std::uint32_t x = std::bit_cast<std::uint32_t>(f);
  const std::uint32_t sign = (x >> 16) & 0x8000u;
  const std::uint32_t abs = x & 0x7fffffffu;
  if (abs >= 0x7f800000u)  // inf or NaN (NaN keeps a quiet payload bit)
    return static_cast<std::uint16_t>(sign | 0x7c00u | (abs > 0x7f800000u ? 0x200u : 0u));
  if (abs >= 0x477ff000u) return static_cast<std::uint16_t>(sign | 0x7c00u);  // rounds to >= 65520: inf
  if (abs < 0x38800000u) {  // below the smallest normal half: subnormal or zero
    if (abs < 0x33000000u) return static_cast<std::uint16_t>(sign);  // < half the smallest subnormal
    const std::uint32_t exp = abs >> 23;
    const std::uint32_t mant = (abs & 0x7fffffu) | 0x800000u;
    // value = mant * 2^(exp - 150) = m * 2^-24  =>  m = mant >> (126 - exp), with shift in (13, 24]
    const std::uint32_t shift = 126u - exp;
    std::uint32_t h = mant >> shift;
    const std::uint32_t rem = mant & ((1u << shift) - 1u);
    const std::uint32_t half = 1u << (shift - 1u);
    if (rem > half || (rem == half && (h & 1u))) ++h;
    return static_cast<std::uint16_t>(sign | h);
  }
  std::uint32_t h = ((abs - 0x38000000u) >> 13);
  const std::uint32_t rem = abs & 0x1fffu;
  if (rem > 0x1000u || (rem == 0x1000u && (h & 1u))) ++h;  // carry into the exponent is correct
  return static_cast<std::uint16_t>(sign | h);
}

float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = std::uint32_t{h & 0x8000u} << 16;
  const std::uint32_t exp = (h >> 10) & 0x1fu;
  const std::uint32_t mant = h & 0x3ffu;
  if (exp == 0) {
    const float v = std::ldexp(static_cast<float>(mant), -24);
    return sign ? -v : v;
  }
  if (exp == 31) return std::bit_cast<float>(sign | 0x7f800000u | (mant << 13));
  return std::bit_cast<float>(sign | ((exp + 112u) << 23) | (mant << 13));
}

std::array<float, 4> KernelImage::load(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
  std::array<float, 4> v{0.0f, 0.0f, 0.0f, 1.0f};
  const std::byte* p = bytes.data() + offset(x, y, z);
  const std::uint32_t n = channel_count(format);
  for (std::uint32_t c = 0; c < n; ++c) {
    switch (format) {
      case Format::r8: case Format::rg8: case Format::rgba8:
        v[c] = static_cast<float>(std::to_integer<std::uint8_t>(p[c])) / 255.0f;
        break;
      case Format::r16f: case Format::rg16f: case Format::rgba16f: {
        std::uint16_t h;
        std::memcpy(&h, p + 2 * c, 2);
        v[c] = half_to_float(h);
        break;
      }
      case Format::r32ui: {
        std::uint32_t u;
        std::memcpy(&u, p, 4);
        v[c] = static_cast<float>(u);
        break;
      }
      default:
        std::memcpy(&v[c], p + 4 * c, 4);
    }
  }
  return v;
}

void KernelImage::store(std::uint32_t x, std::uint32_t y, std::uint32_t z, const std::array<float, 4>& v) const {
  std::byte* p = bytes.data() + offset(x, y, z);
  const std::uint32_t n = channel_count(format);
  for (std::uint32_t c = 0; c < n; ++c) {
    switch (format) {
      case Format::r8: case Format::rg8: case Format::rgba8: {
        const float clamped = std::fmin(std::fmax(v[c], 0.0f), 1.0f);
        p[c] = static_cast<std::byte>(static_cast<std::uint8_t>(std::lround(clamped * 255.0f)));
        break;
      }
      case Format::r16f: case Format::rg16f: case Format::rgba16f: {
        const std::uint16_t h = float_to_half(v[c]);
        std::memcpy(p + 2 * c, &h, 2);
        break;
      }
      case Format::r32ui: {
        const std::uint32_t u = v[c] <= 0.0f ? 0u : static_cast<std::uint32_t>(v[c]);
        std::memcpy(p, &u, 4);
        break;
      }
      default:
        std::memcpy(p + 4 * c, &v[c], 4);
    }
  }
}

}  // namespace brume::rhi

// SplitMix64 (Steele, Lea & Flood 2014): the one small seeded generator and 64-bit mixer of the engine.
//
// Procedural builders draw from it (same seed, same scene on every platform), xoshiro256**
// (rng.hpp) seeds its state with it, and lattice hashes use its finaliser, mix().
#pragma once

#include <cstdint>

namespace brume::math {

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}

  // The finaliser alone: a bijective avalanche of 64 bits (stateless hashing of coordinates).
  [[nodiscard]] static constexpr std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  constexpr std::uint64_t next() { return mix(state_ += 0x9E3779B97F4A7C15ull); }
  // Uniform in [0, 1) from the top 24 bits: exact in float, no platform-dependent rounding.
  constexpr float uniform() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }
  constexpr float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  // Uniform in [0, 1) from the top 53 bits.
  constexpr double uniform_double() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

}  // namespace brume::math

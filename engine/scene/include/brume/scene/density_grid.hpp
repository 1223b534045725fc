// DensityGrid: a dense 3-D grid of non-negative unitless densities, x fastest, then y, then z.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::scene {

struct DensityGrid {
  std::string name;
  std::uint32_t size[3] = {0, 0, 0};
  std::vector<float> values;  // size[0] * size[1] * size[2] entries

  [[nodiscard]] std::size_t index(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return (static_cast<std::size_t>(z) * size[1] + y) * size[0] + x;
  }
  [[nodiscard]] float at(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return values[index(x, y, z)];
  }
};

// Every size > 0, values.size() matches, every value finite and >= 0.
[[nodiscard]] Status validate(const DensityGrid& g);

}  // namespace brume::scene

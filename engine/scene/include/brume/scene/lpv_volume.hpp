// LpvVolume: the box a light propagation volume (SSLPV) covers, and its grid resolution.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::scene {

// fixed: the grid covers [bounds_min_m, bounds_max_m]. follow: each frame the grid is placed on
// the world box of the translucent draws that meet [bounds_min_m, bounds_max_m] (the region it
// takes its objects from), with at least follow_margin_cells empty cells on each side (less one
// cell of snapping), so a moving or deforming object stays inside its grid.
enum class LpvBoundsMode : std::uint8_t { fixed, follow };

struct LpvVolume {
  glm::vec3 bounds_min_m{-8.0f};
  glm::vec3 bounds_max_m{8.0f};
  std::uint32_t resolution[3] = {32, 32, 32};  // cells per axis, 1..512
  std::uint32_t propagation_iterations = 8;    // 1..256
  LpvBoundsMode bounds_mode = LpvBoundsMode::fixed;
  std::uint32_t follow_margin_cells = 1;  // follow: 0..(resolution - 1) / 2 on every axis
};

[[nodiscard]] Status validate(const LpvVolume& v);

}  // namespace brume::scene

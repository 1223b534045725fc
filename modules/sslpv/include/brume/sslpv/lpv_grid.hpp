// LpvGrid: one colour channel of a light propagation volume, 4 SH coefficients per cell, SoA.
//
// Storage carries one cell of zeros around the nx x ny x nz interior, so the propagation gathers
// without branches and the volume is closed: what would flow into the border is lost, never
// reflected back.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::sslpv {

struct GridDims {
  std::uint32_t nx = 0, ny = 0, nz = 0;
  [[nodiscard]] std::size_t cells() const { return std::size_t{nx} * ny * nz; }
};

// 1..512 cells per axis; `where` names the caller in the error.
[[nodiscard]] Status validate_dims(GridDims d, const char* where);

class LpvGrid {
 public:
  LpvGrid() = default;
  explicit LpvGrid(GridDims d);  // d must be valid (validate_dims)

  [[nodiscard]] GridDims dims() const { return dims_; }
  // Index of interior cell (x, y, z) in the padded storage.
  [[nodiscard]] std::size_t index(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return (std::size_t{z + 1} * (dims_.ny + 2) + (y + 1)) * (dims_.nx + 2) + (x + 1);
  }
  [[nodiscard]] std::size_t stride_y() const { return dims_.nx + 2; }
  [[nodiscard]] std::size_t stride_z() const { return std::size_t{dims_.nx + 2} * (dims_.ny + 2); }

  [[nodiscard]] float& at(int k, std::uint32_t x, std::uint32_t y, std::uint32_t z) { return c_[k][index(x, y, z)]; }
  [[nodiscard]] float at(int k, std::uint32_t x, std::uint32_t y, std::uint32_t z) const { return c_[k][index(x, y, z)]; }
  [[nodiscard]] float* data(int k) { return c_[k].data(); }
  [[nodiscard]] const float* data(int k) const { return c_[k].data(); }

  void clear();
  // Sum of c0 over the interior (double): the grid's flux is 2 sqrt(pi) times it.
  [[nodiscard]] double sum_c0() const;

 private:
  GridDims dims_{};
  std::array<std::vector<float>, 4> c_;
};

}  // namespace brume::sslpv

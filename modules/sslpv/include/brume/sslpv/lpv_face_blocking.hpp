// LpvFaceBlocking: a sub-cell blocking potential, one transmittance per cell face.
//
// The over-dissipation fix (LpvMedium::remove_outside) stops light only in cells that hold no
// object. A gap thinner than a cell between two objects leaves no such cell: the cell that holds the
// gap overlaps both objects, and the grid carries light across it as if the objects were one. What
// the grid can carry instead is the gap's geometry at the face it lies nearest to: the fraction of
// that face the gap's surfaces cover. The transfer across a face (band 0 and band 1 alike) is scaled
// by 1 - coverage; a face no surface covers (transmittance 1) leaves the step bit-identical to the
// unblocked kernel's.
#pragma once

#include <cstdint>

#include "brume/base/error.hpp"
#include "brume/sslpv/lpv_grid.hpp"

namespace brume::sslpv {

class LpvFaceBlocking {
 public:
  LpvFaceBlocking() = default;
  // Every face open (transmittance 1). d must be valid (validate_dims).
  explicit LpvFaceBlocking(GridDims d);

  // The face between interior cell (x, y, z) and its neighbour at +axis (axis 0 x, 1 y, 2 z; the
  // neighbour may be the closed border), covered by `coverage` in [0, 1]. Errors name the axis, the
  // cell and the value.
  [[nodiscard]] Status set_coverage(int axis, std::uint32_t x, std::uint32_t y, std::uint32_t z, double coverage);

  [[nodiscard]] GridDims dims() const { return t_.dims(); }
  // Transmittance of each cell's +axis face, padded like LpvGrid (border entries 1).
  [[nodiscard]] const float* open(int axis) const { return t_.data(axis); }
  // Whether any face is covered at all (none: the propagator keeps its unblocked kernel).
  [[nodiscard]] bool any() const { return any_; }

 private:
  LpvGrid t_;  // slots 0..2: x, y, z faces
  bool any_ = false;
};

}  // namespace brume::sslpv

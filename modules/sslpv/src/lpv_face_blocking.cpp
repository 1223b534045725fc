// Per-face transmittances of the sub-cell blocking potential, checked.
#include "brume/sslpv/lpv_face_blocking.hpp"

#include <algorithm>
#include <cmath>

#include "brume/sslpv/sslpv_error.hpp"

namespace brume::sslpv {

LpvFaceBlocking::LpvFaceBlocking(GridDims d) : t_(d) {
  for (int a = 0; a < 3; ++a) {
    float* p = t_.data(a);
    const std::size_t n = std::size_t{d.nx + 2} * (d.ny + 2) * (d.nz + 2);
    std::fill(p, p + n, 1.0f);
  }
}

Status LpvFaceBlocking::set_coverage(int axis, std::uint32_t x, std::uint32_t y, std::uint32_t z, double coverage) {
  const GridDims d = t_.dims();
  if (axis < 0 || axis > 2)
    return make_error(SslpvErrc::bad_grid, "LpvFaceBlocking::set_coverage: axis = {} is not 0, 1 or 2", axis);
  if (x >= d.nx || y >= d.ny || z >= d.nz)
    return make_error(SslpvErrc::bad_grid, "LpvFaceBlocking::set_coverage: cell ({}, {}, {}) is outside the {}x{}x{} grid",
                      x, y, z, d.nx, d.ny, d.nz);
  if (!(coverage >= 0.0 && coverage <= 1.0))
    return make_error(SslpvErrc::bad_grid, "LpvFaceBlocking::set_coverage: coverage = {} of axis {} face of cell ({}, {}, {}) is not in [0, 1]",
                      coverage, axis, x, y, z);
  t_.at(axis, x, y, z) = static_cast<float>(1.0 - coverage);
  any_ = any_ || coverage > 0.0;
  return {};
}

}  // namespace brume::sslpv

// LpvGrid storage and the dims check.
#include "brume/sslpv/lpv_grid.hpp"

#include <algorithm>

#include "brume/sslpv/sslpv_error.hpp"

namespace brume::sslpv {

Status validate_dims(GridDims d, const char* where) {
  constexpr std::uint32_t kMax = 512;
  if (d.nx < 1 || d.ny < 1 || d.nz < 1 || d.nx > kMax || d.ny > kMax || d.nz > kMax)
    return make_error(SslpvErrc::bad_grid, "{}: grid resolution {}x{}x{} is not 1..{} per axis", where, d.nx, d.ny,
                      d.nz, kMax);
  return {};
}

LpvGrid::LpvGrid(GridDims d) : dims_(d) {
  const std::size_t n = std::size_t{d.nx + 2} * (d.ny + 2) * (d.nz + 2);
  for (auto& v : c_) v.assign(n, 0.0f);
}

void LpvGrid::clear() {
  for (auto& v : c_) std::fill(v.begin(), v.end(), 0.0f);
}

double LpvGrid::sum_c0() const {
  double s = 0.0;
  for (std::uint32_t z = 0; z < dims_.nz; ++z)
    for (std::uint32_t y = 0; y < dims_.ny; ++y)
      for (std::uint32_t x = 0; x < dims_.nx; ++x) s += static_cast<double>(at(0, x, y, z));
  return s;
}

}  // namespace brume::sslpv

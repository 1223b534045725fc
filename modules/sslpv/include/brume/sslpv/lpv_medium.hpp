// LpvMedium: the per-cell factors one propagation step applies to a SOURCE cell's coefficients.
//
//   band 0: exp(-sigma_t dx)                          (absorption over one cell width, Beer's law)
//   band 1: exp(-sigma_t dx) ((1 - s) + s g)          (and the paper's scattering model, p_l = g^l)
// with sigma_t in 1/length, dx the cell width in the same length, s = sigma_s' in [0, 1]
// (dimensionless, as in the paper) and g in [-1, 1] (Henyey-Greenstein). Band 0 has no scattering
// factor: (1 - s) + s g^0 = 1.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/sslpv/lpv_grid.hpp"

namespace brume::sslpv {

struct MediumParams {
  double sigma_t = 0.0;        // >= 0, finite, 1/length
  double sigma_s_prime = 0.0;  // [0, 1]
  double g = 0.0;              // [-1, 1]
};

class LpvMedium {
 public:
  // One set of parameters everywhere.
  [[nodiscard]] static Result<LpvMedium> homogeneous(GridDims d, MediumParams p, double cell_size);
  // One value per interior cell, x fastest then y then z (each span has d.cells() entries).
  [[nodiscard]] static Result<LpvMedium> heterogeneous(GridDims d, std::span<const double> sigma_t,
                                                       std::span<const double> sigma_s_prime,
                                                       std::span<const double> g, double cell_size);

  // The over-dissipation fix (Borlum et al. 2011, Fig. 8: their grid keeps propagating the light
  // that has left the object, which spreads through the empty cells and is lost to it): a cell
  // outside the object (occupancy 0) keeps what it receives for the step that brought it, so the
  // accumulation holds the light on its way out through the surface, but passes none of it on.
  // occupancy: one entry per interior cell, x fastest then y then z, nonzero inside. All-inside
  // leaves the medium unchanged.
  [[nodiscard]] Status remove_outside(std::span<const std::uint8_t> occupancy);

  [[nodiscard]] GridDims dims() const { return band0_.dims(); }
  // Padded like LpvGrid (coefficient slot 0: band 0, slot 1: band 1).
  [[nodiscard]] const float* band0() const { return band0_.data(0); }
  [[nodiscard]] const float* band1() const { return band0_.data(1); }

 private:
  LpvGrid band0_;  // slots 0 and 1 used
};

}  // namespace brume::sslpv

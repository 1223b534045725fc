// LpvPropagator: the frame's propagation kernel (float, SoA, CPU), ping-pong grids plus an
// accumulation grid.
//
// Grids g_0 (what was injected), g_1, ..., g_S; g_k = P(g_{k-1}), where P gathers into each cell,
// from each of its 6 axial neighbours n, M_side * (medium factors of n) * c(n). The accumulation
// grid holds sum_{k = skip .. S} g_k (skip = 2 by default, as the paper: the first grids are still
// concentrated at the injection cells and flicker). Every cell is computed by the same sequence of
// float operations whatever the chunking, so the result is bit-identical for every thread count.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "brume/base/error.hpp"
#include "brume/jobs/parallel_for.hpp"
#include "brume/sslpv/lpv_face_blocking.hpp"
#include "brume/sslpv/lpv_grid.hpp"
#include "brume/sslpv/lpv_medium.hpp"

namespace brume::sslpv {

struct PropagationSettings {
  std::uint32_t skip = 2;  // the first grids g_0 .. g_{skip-1} are not accumulated
};

// The nonzero entries of one side's matrix, by the symmetry of the setting: with a the band-1
// index along the side's axis and b, c the two others,
//   dst0 += m00 s0 + m0a sa,  dsta += ma0 s0 + maa sa,  dstb += mbb sb,  dstc += mbb sc.
struct SideTransfer {
  int axis_index = 0;  // a: 3 for x, 1 for y, 2 for z
  float m00 = 0, m0a = 0, ma0 = 0, maa = 0, mbb = 0;
};

// One colour channel's grids as padded SoA arrays held elsewhere (a device buffer the null
// device maps): the source grid, the destination, the accumulation and the medium factors, each
// laid out as LpvGrid (interior cell (x, y, z) at LpvGrid::index).
struct GridArrays {
  const float* src[4];
  float* dst[4];
  float* acc[4];
  const float* f0;
  const float* f1;
};

// The step's gather for the interior cells [first, last) (x fastest, then y, then z): each
// destination cell is zeroed, gets the six sides' transfers in SourceSide order and, with
// `accumulate`, is added to the accumulation. What LpvPropagator::step runs per z-slice, exposed
// for kernels that split the grid differently; a cell's float operations are the same either way.
void propagate_cells(const GridArrays& g, GridDims d, const std::array<SideTransfer, 6>& sides, std::size_t first,
                     std::size_t last, bool accumulate);
// The same with each neighbour's transfer scaled by the transmittance of the face it crosses
// (b.open(axis), padded): with every face open, the same floats as propagate_cells.
void propagate_cells_blocked(const GridArrays& g, GridDims d, const std::array<SideTransfer, 6>& sides,
                             const LpvFaceBlocking& b, std::size_t first, std::size_t last, bool accumulate);

// The crossing readout. The accumulation Sum_k g_k counts a packet once for every step it spends
// in a cell (a path-length, fluence-like sum), so reading it as the radiance of an area light grows
// with the steps a packet stays and with the grid resolution. What a cell passes across its face
// toward n each step, summed over the steps, counts every packet that crosses once: at the surface
// it is the exitance times the face's area. Band 0 of that flux is 2 sqrt(pi) (m00 f0 c00 + m0a f1
// c1(n)) (the band-0 row of the matrix of the source at -n, c1(n) = n . (c11, c1-1, c10)); written
// as coefficients c' whose sh2_exit_factor(c', n) is that flux / pi: c00' = band0 f0 c00,
// c1' = band1 f1 c1 with band0 = 2 m00 and band1 = (4 / sqrt 3) m0a.
struct CrossingScales {
  float band0 = 0, band1 = 0;
};
[[nodiscard]] CrossingScales crossing_scales(const SideTransfer& minus_x);

class LpvPropagator {
 public:
  // The medium fixes the grid's dims. Fails on a matrix entry the sparse kernel would drop that is
  // not zero to 1e-12 (it never is: a guard on the symmetry the kernel relies on).
  [[nodiscard]] static Result<LpvPropagator> create(LpvMedium medium, PropagationSettings settings = {});

  [[nodiscard]] GridDims dims() const { return medium_.dims(); }
  // g_0: write the injected coefficients here, then call reset_steps() (or construct fresh).
  [[nodiscard]] LpvGrid& current() { return grids_[cur_]; }
  [[nodiscard]] const LpvGrid& current() const { return grids_[cur_]; }
  [[nodiscard]] const LpvGrid& accumulated() const { return accum_; }
  [[nodiscard]] std::uint32_t steps_done() const { return steps_; }
  [[nodiscard]] const std::array<SideTransfer, 6>& transfers() const { return sides_; }

  // The sub-cell blocking potential (its dims must be the medium's); with no face covered the
  // unblocked kernel runs.
  [[nodiscard]] Status set_face_blocking(LpvFaceBlocking b);

  // Clears the accumulation and starts counting at g_0 = current() (accumulating it if skip == 0).
  void reset_steps();
  // One step P; parallel over z-slices through pf (serial when pf has no scheduler).
  void step(const jobs::ParallelFor& pf = {});
  void run(std::uint32_t steps, const jobs::ParallelFor& pf = {});

 private:
  LpvPropagator() = default;
  void accumulate(const LpvGrid& g);

  LpvMedium medium_;
  LpvFaceBlocking blocking_;
  PropagationSettings settings_{};
  std::array<SideTransfer, 6> sides_{};
  std::array<LpvGrid, 2> grids_;
  LpvGrid accum_;
  int cur_ = 0;
  std::uint32_t steps_ = 0;
};

}  // namespace brume::sslpv

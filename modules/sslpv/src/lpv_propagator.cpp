// The gather kernel: per destination cell, 6 neighbours through their sparse transfer matrices.
#include "brume/sslpv/lpv_propagator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "brume/sslpv/propagation_matrices.hpp"
#include "brume/sslpv/sslpv_error.hpp"

namespace brume::sslpv {
namespace {

// Band-1 slot along each axis (x, y, z) in the order c00, c1-1, c10, c11.
constexpr int kAxisSlot[3] = {3, 1, 2};

Result<SideTransfer> sparse_side(const Mat4& m, int side) {
  const int a = kAxisSlot[side / 2];
  const int b = a == 1 ? 2 : 1;
  const int c = a == 3 ? 2 : 3;
  constexpr double kZero = 1e-12;
  for (int r = 0; r < 4; ++r)
    for (int col = 0; col < 4; ++col) {
      const bool kept = (r == 0 || r == a) ? (col == 0 || col == a) : (col == r);
      if (!kept && std::fabs(m[r][col]) > kZero)
        return make_error(SslpvErrc::bad_grid, "LpvPropagator: side {} matrix entry [{}][{}] = {} is not zero", side, r,
                          col, m[r][col]);
    }
  if (std::fabs(m[b][b] - m[c][c]) > kZero)
    return make_error(SslpvErrc::bad_grid, "LpvPropagator: side {} transverse entries {} and {} differ", side, m[b][b],
                      m[c][c]);
  SideTransfer t;
  t.axis_index = a;
  t.m00 = static_cast<float>(m[0][0]);
  t.m0a = static_cast<float>(m[0][a]);
  t.ma0 = static_cast<float>(m[a][0]);
  t.maa = static_cast<float>(m[a][a]);
  t.mbb = static_cast<float>(m[b][b]);
  return t;
}

struct RowPointers {
  const float* c[4];
  const float* f0;
  const float* f1;
  float* d[4];
  float* acc[4];
};

// One side's transfer into a row of n destination cells, the sources' pointers already offset.
inline void side_row(const float* c0, const float* ca, const float* cb, const float* cc, const float* f0,
                     const float* f1, float* __restrict d0, float* __restrict da, float* __restrict db,
                     float* __restrict dc, SideTransfer t, std::size_t n) {
  const float m00 = t.m00, m0a = t.m0a, ma0 = t.ma0, maa = t.maa, mbb = t.mbb;
  for (std::size_t x = 0; x < n; ++x) {
    const float s0 = c0[x] * f0[x];
    const float sa = ca[x] * f1[x];
    d0[x] += m00 * s0 + m0a * sa;
    da[x] += ma0 * s0 + maa * sa;
    db[x] += mbb * (cb[x] * f1[x]);
    dc[x] += mbb * (cc[x] * f1[x]);
  }
}

// Adds one side's transfer from the neighbours at `off`. A is the band-1 slot along the side's
// axis; B and C the other two.
template <int A>
inline void gather_side(const RowPointers& p, std::ptrdiff_t off, const SideTransfer& t, std::size_t n,
                        std::size_t base) {
  constexpr int B = A == 1 ? 2 : 1;
  constexpr int C = A == 3 ? 2 : 3;
  const std::ptrdiff_t s = static_cast<std::ptrdiff_t>(base) + off;
  side_row(p.c[0] + s, p.c[A] + s, p.c[B] + s, p.c[C] + s, p.f0 + s, p.f1 + s, p.d[0] + base, p.d[A] + base,
           p.d[B] + base, p.d[C] + base, t, n);
}

}  // namespace

Result<LpvPropagator> LpvPropagator::create(LpvMedium medium, PropagationSettings settings) {
  BRUME_TRY(validate_dims(medium.dims(), "LpvPropagator"));
  LpvPropagator p;
  const auto& ms = propagation_matrices();
  for (int s = 0; s < kSourceSides; ++s) {
    auto t = sparse_side(ms[s], s);
    if (!t.ok()) return t.error();
    p.sides_[s] = *t;
  }
  p.settings_ = settings;
  const GridDims d = medium.dims();
  p.medium_ = std::move(medium);
  p.grids_ = {LpvGrid(d), LpvGrid(d)};
  p.accum_ = LpvGrid(d);
  p.reset_steps();
  return p;
}

void LpvPropagator::reset_steps() {
  accum_.clear();
  steps_ = 0;
  if (settings_.skip == 0) accumulate(grids_[cur_]);
}

void LpvPropagator::accumulate(const LpvGrid& g) {
  const GridDims d = g.dims();
  for (int k = 0; k < 4; ++k)
    for (std::uint32_t z = 0; z < d.nz; ++z)
      for (std::uint32_t y = 0; y < d.ny; ++y) {
        const std::size_t i = g.index(0, y, z);
        const float* __restrict s = g.data(k) + i;
        float* __restrict a = accum_.data(k) + i;
        for (std::uint32_t x = 0; x < d.nx; ++x) a[x] += s[x];
      }
}

void propagate_cells(const GridArrays& g, GridDims d, const std::array<SideTransfer, 6>& t, std::size_t first,
                     std::size_t last, bool accumulate) {
  RowPointers p{};
  for (int k = 0; k < 4; ++k) {
    p.c[k] = g.src[k];
    p.d[k] = g.dst[k];
    p.acc[k] = g.acc[k];
  }
  p.f0 = g.f0;
  p.f1 = g.f1;
  const auto sy = static_cast<std::ptrdiff_t>(d.nx) + 2;
  const std::ptrdiff_t sz = sy * (static_cast<std::ptrdiff_t>(d.ny) + 2);
  // Neighbour offsets in SourceSide order: the source at -x of the destination is at index - 1.
  const std::ptrdiff_t off[6] = {-1, 1, -sy, sy, -sz, sz};
  const std::size_t row = d.nx, slice = std::size_t{d.nx} * d.ny;
  std::size_t cell = first;
  while (cell < last) {
    const std::size_t x0 = cell % row, y = (cell / row) % d.ny, z = cell / slice;
    const std::size_t n = std::min(row - x0, last - cell);
    const std::size_t base = static_cast<std::size_t>((static_cast<std::ptrdiff_t>(z) + 1) * sz +
                                                      (static_cast<std::ptrdiff_t>(y) + 1) * sy) + x0 + 1;
    for (int k = 0; k < 4; ++k)
      for (std::size_t x = 0; x < n; ++x) p.d[k][base + x] = 0.0f;
    gather_side<3>(p, off[0], t[0], n, base);
    gather_side<3>(p, off[1], t[1], n, base);
    gather_side<1>(p, off[2], t[2], n, base);
    gather_side<1>(p, off[3], t[3], n, base);
    gather_side<2>(p, off[4], t[4], n, base);
    gather_side<2>(p, off[5], t[5], n, base);
    if (accumulate)
      for (int k = 0; k < 4; ++k)
        for (std::size_t x = 0; x < n; ++x) p.acc[k][base + x] += p.d[k][base + x];
    cell += n;
  }
}

void LpvPropagator::step(const jobs::ParallelFor& pf) {
  const LpvGrid& src = grids_[cur_];
  LpvGrid& dst = grids_[1 - cur_];
  const GridDims d = src.dims();
  const bool acc = steps_ + 1 >= settings_.skip;
  GridArrays g{};
  for (int k = 0; k < 4; ++k) {
    g.src[k] = src.data(k);
    g.dst[k] = dst.data(k);
    g.acc[k] = accum_.data(k);
  }
  g.f0 = medium_.band0();
  g.f1 = medium_.band1();
  const std::size_t slice = std::size_t{d.nx} * d.ny;
  pf(d.nz, 1, [&](std::uint32_t z0, std::uint32_t z1) { propagate_cells(g, d, sides_, z0 * slice, z1 * slice, acc); });
  cur_ = 1 - cur_;
  ++steps_;
}

void LpvPropagator::run(std::uint32_t steps, const jobs::ParallelFor& pf) {
  for (std::uint32_t i = 0; i < steps; ++i) step(pf);
}

}  // namespace brume::sslpv

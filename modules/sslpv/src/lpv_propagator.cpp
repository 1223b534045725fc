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

// Two opposite sides of one axis share their matrices up to the sign of the band-0 <-> axis
// entries (the mirror image of the setting), so each axis costs one pass over its two neighbours:
// with s- the scaled source at the minus side and s+ at the plus side,
//   dst0 += m00 (s0- + s0+) + m0a (sa- - sa+),  dsta += ma0 (s0- - s0+) + maa (sa- + sa+),
//   dstb += mbb (sb- + sb+),                     dstc += mbb (sc- + sc+).
struct AxisTransfer {
  float m00, m0a, ma0, maa, mbb;
};

AxisTransfer axis_of(const SideTransfer& minus) { return {minus.m00, minus.m0a, minus.ma0, minus.maa, minus.mbb}; }

// One row of m destination cells: all six neighbours, each source scaled by its medium factors,
// the destination written once (and added to the accumulation). Every pointer is already at the
// row's first cell; the arrays are distinct (restrict parameters: GCC vectorises the loop over x
// only when told so through parameters, not through restrict locals).
// An AVX2 clone beside the SSE2 default on x86-64 (GCC's ifunc dispatch): 8 lanes instead of 4
// (measured 1.6x per cell-step). AVX2 without FMA does per lane the very float operations of the
// SSE2 and scalar code, so both clones give the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define BRUME_SSLPV_ROW_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define BRUME_SSLPV_ROW_CLONES
#endif

template <bool kAccumulate>
BRUME_SSLPV_ROW_CLONES void gather_row(const float* __restrict c0, const float* __restrict c1, const float* __restrict c2,
                const float* __restrict c3, const float* __restrict f0, const float* __restrict f1,
                float* __restrict d0, float* __restrict d1, float* __restrict d2, float* __restrict d3,
                float* __restrict a0, float* __restrict a1, float* __restrict a2, float* __restrict a3,
                std::ptrdiff_t sy, std::ptrdiff_t sz, AxisTransfer X, AxisTransfer Y, AxisTransfer Z,
                std::ptrdiff_t m) {
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    // Neighbour p's scaled coefficients: s0 = c0 f0, sk = ck f1 (k = 1..3).
    const std::ptrdiff_t xm = i - 1, xp = i + 1, ym = i - sy, yp = i + sy, zm = i - sz, zp = i + sz;
    const float xm0 = c0[xm] * f0[xm], xp0 = c0[xp] * f0[xp];
    const float ym0 = c0[ym] * f0[ym], yp0 = c0[yp] * f0[yp];
    const float zm0 = c0[zm] * f0[zm], zp0 = c0[zp] * f0[zp];
    const float xm1 = f1[xm], xp1 = f1[xp], ym1 = f1[ym], yp1 = f1[yp], zm1 = f1[zm], zp1 = f1[zp];
    // Band 1 along x is slot 3, along y slot 1, along z slot 2.
    const float x3m = c3[xm] * xm1, x3p = c3[xp] * xp1, x1 = c1[xm] * xm1 + c1[xp] * xp1, x2 = c2[xm] * xm1 + c2[xp] * xp1;
    const float y1m = c1[ym] * ym1, y1p = c1[yp] * yp1, y2 = c2[ym] * ym1 + c2[yp] * yp1, y3 = c3[ym] * ym1 + c3[yp] * yp1;
    const float z2m = c2[zm] * zm1, z2p = c2[zp] * zp1, z1 = c1[zm] * zm1 + c1[zp] * zp1, z3 = c3[zm] * zm1 + c3[zp] * zp1;
    const float r0 = (X.m00 * (xm0 + xp0) + X.m0a * (x3m - x3p)) + (Y.m00 * (ym0 + yp0) + Y.m0a * (y1m - y1p)) +
                     (Z.m00 * (zm0 + zp0) + Z.m0a * (z2m - z2p));
    const float r1 = (Y.ma0 * (ym0 - yp0) + Y.maa * (y1m + y1p)) + (X.mbb * x1 + Z.mbb * z1);
    const float r2 = (Z.ma0 * (zm0 - zp0) + Z.maa * (z2m + z2p)) + (X.mbb * x2 + Y.mbb * y2);
    const float r3 = (X.ma0 * (xm0 - xp0) + X.maa * (x3m + x3p)) + (Y.mbb * y3 + Z.mbb * z3);
    d0[i] = r0;
    d1[i] = r1;
    d2[i] = r2;
    d3[i] = r3;
    if constexpr (kAccumulate) {
      a0[i] += r0;
      a1[i] += r1;
      a2[i] += r2;
      a3[i] += r3;
    }
  }
}

// gather_row with every neighbour's factors scaled by the transmittance of the face it crosses: the
// -x neighbour crosses the destination's -x face (ox[i - 1]), the +x one its +x face (ox[i]), and so
// on. Scalar (the rare case of sub-cell geometry); with all faces 1 each product is the unscaled factor.
template <bool kAccumulate>
void gather_row_blocked(const float* c0, const float* c1, const float* c2, const float* c3, const float* f0,
                        const float* f1, const float* ox, const float* oy, const float* oz, float* d0, float* d1,
                        float* d2, float* d3, float* a0, float* a1, float* a2, float* a3, std::ptrdiff_t sy,
                        std::ptrdiff_t sz, AxisTransfer X, AxisTransfer Y, AxisTransfer Z, std::ptrdiff_t m) {
  for (std::ptrdiff_t i = 0; i < m; ++i) {
    const std::ptrdiff_t xm = i - 1, xp = i + 1, ym = i - sy, yp = i + sy, zm = i - sz, zp = i + sz;
    const float wxm = ox[xm], wxp = ox[i], wym = oy[ym], wyp = oy[i], wzm = oz[zm], wzp = oz[i];
    const float xm0 = c0[xm] * (f0[xm] * wxm), xp0 = c0[xp] * (f0[xp] * wxp);
    const float ym0 = c0[ym] * (f0[ym] * wym), yp0 = c0[yp] * (f0[yp] * wyp);
    const float zm0 = c0[zm] * (f0[zm] * wzm), zp0 = c0[zp] * (f0[zp] * wzp);
    const float xm1 = f1[xm] * wxm, xp1 = f1[xp] * wxp, ym1 = f1[ym] * wym, yp1 = f1[yp] * wyp, zm1 = f1[zm] * wzm,
                zp1 = f1[zp] * wzp;
    const float x3m = c3[xm] * xm1, x3p = c3[xp] * xp1, x1 = c1[xm] * xm1 + c1[xp] * xp1, x2 = c2[xm] * xm1 + c2[xp] * xp1;
    const float y1m = c1[ym] * ym1, y1p = c1[yp] * yp1, y2 = c2[ym] * ym1 + c2[yp] * yp1, y3 = c3[ym] * ym1 + c3[yp] * yp1;
    const float z2m = c2[zm] * zm1, z2p = c2[zp] * zp1, z1 = c1[zm] * zm1 + c1[zp] * zp1, z3 = c3[zm] * zm1 + c3[zp] * zp1;
    const float r0 = (X.m00 * (xm0 + xp0) + X.m0a * (x3m - x3p)) + (Y.m00 * (ym0 + yp0) + Y.m0a * (y1m - y1p)) +
                     (Z.m00 * (zm0 + zp0) + Z.m0a * (z2m - z2p));
    const float r1 = (Y.ma0 * (ym0 - yp0) + Y.maa * (y1m + y1p)) + (X.mbb * x1 + Z.mbb * z1);
    const float r2 = (Z.ma0 * (zm0 - zp0) + Z.maa * (z2m + z2p)) + (X.mbb * x2 + Y.mbb * y2);
    const float r3 = (X.ma0 * (xm0 - xp0) + X.maa * (x3m + x3p)) + (Y.mbb * y3 + Z.mbb * z3);
    d0[i] = r0;
    d1[i] = r1;
    d2[i] = r2;
    d3[i] = r3;
    if constexpr (kAccumulate) {
      a0[i] += r0;
      a1[i] += r1;
      a2[i] += r2;
      a3[i] += r3;
    }
  }
}

template <bool kAccumulate>
void gather_row_at(const GridArrays& g, std::ptrdiff_t sy, std::ptrdiff_t sz, const AxisTransfer (&ax)[3],
                   std::size_t base, std::size_t n) {
  const auto b = static_cast<std::ptrdiff_t>(base);
  gather_row<kAccumulate>(g.src[0] + b, g.src[1] + b, g.src[2] + b, g.src[3] + b, g.f0 + b, g.f1 + b, g.dst[0] + b,
                          g.dst[1] + b, g.dst[2] + b, g.dst[3] + b, g.acc[0] + b, g.acc[1] + b, g.acc[2] + b,
                          g.acc[3] + b, sy, sz, ax[0], ax[1], ax[2], static_cast<std::ptrdiff_t>(n));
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
  // The kernel pairs each axis's two sides (mirror images): it uses the minus side's entries for
  // both, so the plus side must equal them with the band-0 <-> axis entries negated.
  for (int s = 0; s < kSourceSides; s += 2) {
    const Mat4& lo = ms[s];
    const Mat4& hi = ms[s + 1];
    const int a = kAxisSlot[s / 2];
    const int b = a == 1 ? 2 : 1;
    constexpr double kTol = 1e-12;
    if (std::fabs(lo[0][0] - hi[0][0]) > kTol || std::fabs(lo[a][a] - hi[a][a]) > kTol ||
        std::fabs(lo[b][b] - hi[b][b]) > kTol || std::fabs(lo[0][a] + hi[0][a]) > kTol ||
        std::fabs(lo[a][0] + hi[a][0]) > kTol)
      return make_error(SslpvErrc::bad_grid, "LpvPropagator: sides {} and {} are not mirror images", s, s + 1);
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

CrossingScales crossing_scales(const SideTransfer& minus_x) {
  return {static_cast<float>(2.0 * static_cast<double>(minus_x.m00)),
          static_cast<float>(4.0 / std::sqrt(3.0) * static_cast<double>(minus_x.m0a))};
}

void propagate_cells(const GridArrays& g, GridDims d, const std::array<SideTransfer, 6>& t, std::size_t first,
                     std::size_t last, bool accumulate) {
  const AxisTransfer ax[3] = {axis_of(t[0]), axis_of(t[2]), axis_of(t[4])};
  const auto sy = static_cast<std::ptrdiff_t>(d.nx) + 2;
  const std::ptrdiff_t sz = sy * (static_cast<std::ptrdiff_t>(d.ny) + 2);
  const std::size_t row = d.nx, slice = std::size_t{d.nx} * d.ny;
  std::size_t cell = first;
  while (cell < last) {
    const std::size_t x0 = cell % row, y = (cell / row) % d.ny, z = cell / slice;
    const std::size_t n = std::min(row - x0, last - cell);
    const std::size_t base = static_cast<std::size_t>((static_cast<std::ptrdiff_t>(z) + 1) * sz +
                                                      (static_cast<std::ptrdiff_t>(y) + 1) * sy) + x0 + 1;
    if (accumulate)
      gather_row_at<true>(g, sy, sz, ax, base, n);
    else
      gather_row_at<false>(g, sy, sz, ax, base, n);
    cell += n;
  }
}

void propagate_cells_blocked(const GridArrays& g, GridDims d, const std::array<SideTransfer, 6>& t,
                             const LpvFaceBlocking& b, std::size_t first, std::size_t last, bool accumulate) {
  const AxisTransfer ax[3] = {axis_of(t[0]), axis_of(t[2]), axis_of(t[4])};
  const auto sy = static_cast<std::ptrdiff_t>(d.nx) + 2;
  const std::ptrdiff_t sz = sy * (static_cast<std::ptrdiff_t>(d.ny) + 2);
  const std::size_t row = d.nx, slice = std::size_t{d.nx} * d.ny;
  std::size_t cell = first;
  while (cell < last) {
    const std::size_t x0 = cell % row, y = (cell / row) % d.ny, z = cell / slice;
    const std::size_t n = std::min(row - x0, last - cell);
    const auto o = static_cast<std::ptrdiff_t>((static_cast<std::ptrdiff_t>(z) + 1) * sz +
                                               (static_cast<std::ptrdiff_t>(y) + 1) * sy) + static_cast<std::ptrdiff_t>(x0) + 1;
    const auto m = static_cast<std::ptrdiff_t>(n);
    if (accumulate)
      gather_row_blocked<true>(g.src[0] + o, g.src[1] + o, g.src[2] + o, g.src[3] + o, g.f0 + o, g.f1 + o, b.open(0) + o,
                               b.open(1) + o, b.open(2) + o, g.dst[0] + o, g.dst[1] + o, g.dst[2] + o, g.dst[3] + o,
                               g.acc[0] + o, g.acc[1] + o, g.acc[2] + o, g.acc[3] + o, sy, sz, ax[0], ax[1], ax[2], m);
    else
      gather_row_blocked<false>(g.src[0] + o, g.src[1] + o, g.src[2] + o, g.src[3] + o, g.f0 + o, g.f1 + o, b.open(0) + o,
                                b.open(1) + o, b.open(2) + o, g.dst[0] + o, g.dst[1] + o, g.dst[2] + o, g.dst[3] + o,
                                g.acc[0] + o, g.acc[1] + o, g.acc[2] + o, g.acc[3] + o, sy, sz, ax[0], ax[1], ax[2], m);
    cell += n;
  }
}

Status LpvPropagator::set_face_blocking(LpvFaceBlocking b) {
  const GridDims d = dims(), e = b.dims();
  if (d.nx != e.nx || d.ny != e.ny || d.nz != e.nz)
    return make_error(SslpvErrc::bad_grid, "LpvPropagator::set_face_blocking: blocking is {}x{}x{}, the grid {}x{}x{}",
                      e.nx, e.ny, e.nz, d.nx, d.ny, d.nz);
  blocking_ = std::move(b);
  return {};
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
  // About 8192 cells a chunk: enough work to pay for a claim, and several chunks per worker so a
  // preempted worker delays the step's end by a small chunk only.
  const auto grain = static_cast<std::uint32_t>(std::max<std::size_t>(1, (8192 + slice - 1) / slice));
  if (blocking_.any())
    pf(d.nz, grain, [&](std::uint32_t z0, std::uint32_t z1) {
      propagate_cells_blocked(g, d, sides_, blocking_, z0 * slice, z1 * slice, acc);
    });
  else
    pf(d.nz, grain, [&](std::uint32_t z0, std::uint32_t z1) { propagate_cells(g, d, sides_, z0 * slice, z1 * slice, acc); });
  cur_ = 1 - cur_;
  ++steps_;
}

void LpvPropagator::run(std::uint32_t steps, const jobs::ParallelFor& pf) {
  for (std::uint32_t i = 0; i < steps; ++i) step(pf);
}

}  // namespace brume::sslpv

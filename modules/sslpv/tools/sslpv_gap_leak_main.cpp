// brume-sslpv-gap-leak: light leaking across a thin air gap between two objects (Borlum et al.
// 2011, Sec. 6: "artificial light bleeding across regions that block light"), without and with
// LpvMedium::remove_outside.
//
// A closed 32 x 16 x 16 grid of 1 mm cells; two slabs 4 cells thick along x (x = 10..13 and
// x = 15..18, all of y and z) with a one-cell air gap at x = 14, Jensen et al. 2001's marble green
// (sigma_s' 2.62 /mm, sigma_a 0.0041 /mm; the module's conversion s = 1 - exp(-sigma_s' dx)). The
// left slab's outer face (x = 10) gets E = 1 at normal incidence: a clamped cosine lobe about +x of
// flux dx^2 per cell of that face. Table: the accumulated flux (2 sqrt(pi) sum c00, per unit of the
// injected flux) in the unlit slab after 8, 16, 32 and 64 steps, without and with the fix; picture:
// the accumulation's band 0 in the slice z = 8 after 32 steps, without (gap_leak_before.png) and with
// (gap_leak_after.png), one scale.
//
// The sub-cell gap (gap_leak_subcell.md): the same grid, the lit slab x in [10, 14.55) mm and the
// unlit one in [14.75, 19) mm, a 0.2 mm gap inside cell 14, which overlaps both slabs, so
// remove_outside finds no empty cell to stop the light. The gap's surfaces lie nearest to the face
// x = 15 between cells 14 and 15: the blocking potential (LpvFaceBlocking) covers that face, wholly
// (the slabs apart) or for y < 8 only (the slabs touching over the other half, merging). The unlit
// slab is read in cells 15..18, the cells it alone fills.
//
//   brume-sslpv-gap-leak <out dir>      (writes gap_leak_before.png, gap_leak_after.png, gap_leak.md,
//                                        gap_leak_subcell.md)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "brume/figure_kit/canvas.hpp"
#include "brume/sslpv/lpv_face_blocking.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sh2.hpp"

using namespace brume;
using namespace brume::sslpv;

namespace {

constexpr std::uint32_t kNx = 32, kNy = 16, kNz = 16;
constexpr double kCellMm = 1.0, kSigmaSPrimeMm = 2.62, kSigmaAMm = 0.0041;

enum class Region { air, lit, unlit };
Region region(std::uint32_t x) {
  if (x >= 10 && x <= 13) return Region::lit;
  if (x >= 15 && x <= 18) return Region::unlit;
  return Region::air;
}

struct Result2 {
  double lit = 0, unlit = 0;
  std::vector<float> slice;
};

Result2 run(std::uint32_t steps, bool fix) {
  const GridDims d{kNx, kNy, kNz};
  auto m = LpvMedium::homogeneous(d, {kSigmaAMm, 1.0 - std::exp(-kSigmaSPrimeMm * kCellMm), 0.0}, kCellMm);
  if (!m) std::abort();
  if (fix) {
    std::vector<std::uint8_t> occ(d.cells());
    for (std::size_t i = 0; i < occ.size(); ++i) occ[i] = region(static_cast<std::uint32_t>(i % kNx)) != Region::air;
    if (!m->remove_outside(occ).ok()) std::abort();
  }
  auto p = LpvPropagator::create(std::move(*m));
  if (!p) std::abort();
  const Sh2 lobe = sh2_clamped_cosine({1.0, 0.0, 0.0});
  for (std::uint32_t z = 0; z < kNz; ++z)
    for (std::uint32_t y = 0; y < kNy; ++y)
      for (int k = 0; k < 4; ++k) p->current().at(k, 10, y, z) = static_cast<float>(lobe[k] * kCellMm * kCellMm / M_PI);
  p->reset_steps();
  p->run(steps);
  Result2 r;
  r.slice.resize(kNx * kNy);
  for (std::uint32_t z = 0; z < kNz; ++z)
    for (std::uint32_t y = 0; y < kNy; ++y)
      for (std::uint32_t x = 0; x < kNx; ++x) {
        const double f = 2.0 * std::sqrt(M_PI) * static_cast<double>(p->accumulated().at(0, x, y, z));
        if (region(x) == Region::lit) r.lit += f;
        if (region(x) == Region::unlit) r.unlit += f;
        if (z == kNz / 2) r.slice[(kNy - 1 - y) * kNx + x] = p->accumulated().at(0, x, y, z);
      }
  return r;
}

enum class Blocking { none, whole_face, half_face };

// The sub-cell gap: every cell of x = 10..18 overlaps a slab (remove_outside keeps them all).
double run_subcell(std::uint32_t steps, Blocking blocking) {
  const GridDims d{kNx, kNy, kNz};
  auto m = LpvMedium::homogeneous(d, {kSigmaAMm, 1.0 - std::exp(-kSigmaSPrimeMm * kCellMm), 0.0}, kCellMm);
  if (!m) std::abort();
  std::vector<std::uint8_t> occ(d.cells());
  for (std::size_t i = 0; i < occ.size(); ++i) {
    const auto x = static_cast<std::uint32_t>(i % kNx);
    occ[i] = x >= 10 && x <= 18;
  }
  if (!m->remove_outside(occ).ok()) std::abort();
  auto p = LpvPropagator::create(std::move(*m));
  if (!p) std::abort();
  if (blocking != Blocking::none) {
    LpvFaceBlocking b(d);
    for (std::uint32_t z = 0; z < kNz; ++z)
      for (std::uint32_t y = 0; y < kNy; ++y)
        if (blocking == Blocking::whole_face || y < kNy / 2)
          if (!b.set_coverage(0, 14, y, z, 1.0).ok()) std::abort();
    if (!p->set_face_blocking(std::move(b)).ok()) std::abort();
  }
  const Sh2 lobe = sh2_clamped_cosine({1.0, 0.0, 0.0});
  for (std::uint32_t z = 0; z < kNz; ++z)
    for (std::uint32_t y = 0; y < kNy; ++y)
      for (int k = 0; k < 4; ++k) p->current().at(k, 10, y, z) = static_cast<float>(lobe[k] * kCellMm * kCellMm / M_PI);
  p->reset_steps();
  p->run(steps);
  double unlit = 0;
  for (std::uint32_t z = 0; z < kNz; ++z)
    for (std::uint32_t y = 0; y < kNy; ++y)
      for (std::uint32_t x = 15; x <= 18; ++x)
        unlit += 2.0 * std::sqrt(M_PI) * static_cast<double>(p->accumulated().at(0, x, y, z));
  return unlit;
}

void picture(const std::vector<float>& slice, float scale, const std::string& path) {
  constexpr int kPx = 10;
  figure_kit::Canvas c(static_cast<int>(kNx) * kPx, static_cast<int>(kNy) * kPx, {0, 0, 0, 255});
  for (std::uint32_t j = 0; j < kNy; ++j)
    for (std::uint32_t i = 0; i < kNx; ++i) {
      // Fourth root against one scale: the faint leak into the unlit slab stays visible.
      const float v = std::pow(std::clamp(slice[j * kNx + i] / scale, 0.0f, 1.0f), 0.25f);
      const auto g = static_cast<std::uint8_t>(std::lround(255.0f * v));
      const figure_kit::Rgba8 col = region(i) == Region::air ? figure_kit::Rgba8{g, static_cast<std::uint8_t>(g / 2), 0, 255}
                                                             : figure_kit::Rgba8{static_cast<std::uint8_t>(g * 3 / 4), g, static_cast<std::uint8_t>(g * 3 / 4), 255};
      c.fill_rect(static_cast<int>(i) * kPx, static_cast<int>(j) * kPx, static_cast<int>(i + 1) * kPx,
                  static_cast<int>(j + 1) * kPx, col);
    }
  if (auto st = c.write_png(path); !st.ok()) {
    std::fprintf(stderr, "%s\n", st.error().message.c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: brume-sslpv-gap-leak <out dir>\n");
    return 2;
  }
  const std::string out = argv[1];
  const double injected = kNy * kNz * kCellMm * kCellMm;
  std::ofstream md(out + "/gap_leak.md");
  md << "# SSLPV light leaking across a one-cell air gap, without and with remove_outside\n\n"
     << "`brume-sslpv-gap-leak docs/sslpv` (modules/sslpv/tools/sslpv_gap_leak_main.cpp): two marble slabs (green: "
     << "sigma_a 0.0041 /mm, sigma_s' 2.62 /mm) 4 cells thick in a closed 32x16x16 grid of 1 mm cells, a one-cell air gap, "
     << "the left slab's outer face lit at normal incidence (E = 1). Accumulated flux per unit of the injected flux, skip 2.\n\n"
     << "| steps | fix | lit slab | unlit slab |\n|---|---|---|---|\n";
  float scale = 0.0f;
  std::vector<float> before, after;
  for (const std::uint32_t steps : {8u, 16u, 32u, 64u})
    for (const bool fix : {false, true}) {
      const Result2 r = run(steps, fix);
      char line[160];
      std::snprintf(line, sizeof line, "| %u | %s | %.4f | %.4e |\n", steps, fix ? "on" : "off", r.lit / injected,
                    r.unlit / injected);
      md << line;
      std::fputs(line, stdout);
      if (steps == 32) {
        (fix ? after : before) = r.slice;
        for (float v : r.slice) scale = std::max(scale, v);
      }
    }
  std::ofstream sub(out + "/gap_leak_subcell.md");
  sub << "# SSLPV light leaking across a gap thinner than a cell, without and with the blocking potential\n\n"
      << "`brume-sslpv-gap-leak docs/sslpv` (modules/sslpv/tools/sslpv_gap_leak_main.cpp): the grid, material and "
      << "light of gap_leak.md; the lit slab x in [10, 14.55) mm, the unlit one in [14.75, 19) mm: a 0.2 mm gap inside "
      << "cell 14, which overlaps both slabs, so remove_outside (on in every row) finds no empty cell. Blocking: "
      << "LpvFaceBlocking covers the face x = 15 (nearest the gap's surfaces) wholly, or for y < 8 only (the slabs "
      << "touching over the other half). Accumulated flux in the unlit slab's own cells (x = 15..18) per unit of the "
      << "injected flux, skip 2.\n\n| steps | no blocking | whole face | half face (touching over y >= 8) |\n|---|---|---|---|\n";
  for (const std::uint32_t steps : {8u, 16u, 32u, 64u}) {
    char line[160];
    std::snprintf(line, sizeof line, "| %u | %.4e | %.4e | %.4e |\n", steps, run_subcell(steps, Blocking::none) / injected,
                  run_subcell(steps, Blocking::whole_face) / injected, run_subcell(steps, Blocking::half_face) / injected);
    sub << line;
    std::fputs(line, stdout);
  }
  picture(before, scale, out + "/gap_leak_before.png");
  picture(after, scale, out + "/gap_leak_after.png");
  return 0;
}

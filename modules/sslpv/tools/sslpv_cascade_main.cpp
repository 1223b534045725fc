// brume-sslpv-cascade: two nested grids on the Monte Carlo's slab (a measurement of the CPU core, not
// yet a module feature): a coarse grid over the whole object and a fine grid of half the cell size
// around the region read out, against a single coarse grid and a single fine grid over the whole slab.
//
// The coupling, per coarse step (two fine steps, so light moves the same distance in both grids):
//  * the fine grid carries one ghost layer beyond its region; before each fine step the ghosts take
//    the coarse cell they lie in, divided by 8 (a coarse cell's light shared by its 8 children), so
//    light enters the fine region from the coarse grid;
//  * after the coarse step the coarse cells inside the fine region are replaced by the sum of their 8
//    fine children, so the light the fine grid computed leaves the region through the coarse grid.
// The light the fine grid sends into its ghosts is dropped (it leaves through the coarse grid's step
// instead). The readout is the crossing readout (crossing_scales) at the slab's centre, in the fine
// grid (cell h/2), with skip 0 (every crossing counted).
//
// The case is brume-sslpv-slab-steady's: slab 60 mm thick, 200 mm wide, top face on a cell face, E = 1
// entering at normal incidence over the whole top, marble (mc_reference.json), converged.
//
//   brume-sslpv-cascade <mc_reference.json> <out.md> [N]   (N coarse cells across, default 32)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "brume/sslpv/interface_optics.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sh2.hpp"

using namespace brume;
using namespace brume::sslpv;

namespace {

constexpr double kWidthMm = 200.0, kThickMm = 60.0, kViewDeg = 20.0;

struct Channel {
  double sigma_a = 0, sigma_s_prime = 0, eta = 1, mc = 0;
};

// A grid over the slab: n cells across of width dx, the slab's `slab` cells then air above; the
// lateral cells [lo, lo + nx) of the full-width grid and, in z, everything (0 .. slab + air).
struct Level {
  std::uint32_t nx = 0, nz = 0, slab = 0;
  double dx = 0;
  LpvPropagator prop;
  LpvMedium medium;
};

Level make_level(const Channel& ch, std::uint32_t nx, std::uint32_t nz, std::uint32_t slab_top, double dx,
                 std::int64_t z_first) {
  const GridDims d{nx, nx, nz};
  auto m = LpvMedium::homogeneous(d, {ch.sigma_a, 1.0 - std::exp(-ch.sigma_s_prime * dx), 0.0}, dx);
  if (!m) std::abort();
  std::vector<std::uint8_t> occ(d.cells());
  for (std::size_t i = 0; i < occ.size(); ++i) {
    const std::int64_t z = static_cast<std::int64_t>(i / (std::size_t{nx} * nx)) + z_first;
    occ[i] = z >= 0 && z < static_cast<std::int64_t>(slab_top);
  }
  if (!m->remove_outside(occ).ok()) std::abort();
  LpvMedium copy = *m;
  auto p = LpvPropagator::create(std::move(*m), {.skip = 0});
  if (!p) std::abort();
  return {nx, nz, slab_top, dx, std::move(*p), std::move(copy)};
}

// E = 1 entering: a clamped cosine lobe about -z of flux dx^2 in every top slab cell.
void inject(LpvGrid& g, std::uint32_t nx, std::uint32_t z, double dx) {
  const Sh2 lobe = sh2_clamped_cosine({0.0, 0.0, -1.0});
  for (std::uint32_t y = 0; y < nx; ++y)
    for (std::uint32_t x = 0; x < nx; ++x)
      for (int k = 0; k < 4; ++k) g.at(k, x, y, z) = static_cast<float>(lobe[k] * dx * dx / M_PI);
}

// pi L (with the exit Fresnel) of the crossing readout through the top face of cell (x, y, z).
double crossing(const Level& l, std::uint32_t x, std::uint32_t y, std::uint32_t z, double t_exit) {
  const CrossingScales cs = crossing_scales(l.prop.transfers()[0]);
  const LpvGrid& a = l.prop.accumulated();
  const std::size_t j = a.index(x, y, z);
  Sh2 c{};
  c[0] = cs.band0 * static_cast<double>(l.medium.band0()[j]) * a.at(0, x, y, z);
  for (int k = 1; k < 4; ++k) c[k] = cs.band1 * static_cast<double>(l.medium.band1()[j]) * a.at(k, x, y, z);
  return t_exit * M_PI * sh2_exit_factor(c, {0.0, 0.0, 1.0}) / (l.dx * l.dx);
}

struct Run {
  double value = 0;
  double ms = 0;
  std::uint32_t steps = 0;
};

Run single(const Channel& ch, std::uint32_t n, std::uint32_t steps) {
  const auto t0 = std::chrono::steady_clock::now();
  const double dx = kWidthMm / n;
  const auto slab = static_cast<std::uint32_t>(std::lround(kThickMm / dx));
  Level l = make_level(ch, n, slab + 1, slab, dx, 0);
  inject(l.prop.current(), n, slab - 1, dx);
  l.prop.reset_steps();
  l.prop.run(steps);
  const double t_exit = fresnel_transmittance(std::cos(kViewDeg * M_PI / 180.0), ch.eta);
  const double v = crossing(l, n / 2, n / 2, slab - 1, t_exit);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return {v, ms, steps};
}

// Coarse n cells across; the fine grid refines the coarse lateral cells [n/4, 3n/4) and every z.
Run cascade(const Channel& ch, std::uint32_t n, std::uint32_t coarse_steps) {
  const auto t0 = std::chrono::steady_clock::now();
  const double h = kWidthMm / n;
  const auto slab = static_cast<std::uint32_t>(std::lround(kThickMm / h));
  const std::uint32_t nzc = slab + 1, lo = n / 4, m = n / 2;
  Level c = make_level(ch, n, nzc, slab, h, 0);
  // Fine: 2m + 2 across (one ghost each side), 2 nzc + 2 in z; fine index i <-> fine cell i - 1 of the region.
  const std::uint32_t nf = 2 * m + 2, nzf = 2 * nzc + 2;
  Level f = make_level(ch, nf, nzf, 2 * slab, h / 2, -1);
  inject(c.prop.current(), n, slab - 1, h);
  // The fine grid's share of the injection: the top fine layer under the region (z index 2 slab - 1 + 1).
  {
    const Sh2 lobe = sh2_clamped_cosine({0.0, 0.0, -1.0});
    for (std::uint32_t y = 1; y + 1 < nf; ++y)
      for (std::uint32_t x = 1; x + 1 < nf; ++x)
        for (int k = 0; k < 4; ++k) f.prop.current().at(k, x, y, 2 * slab) = static_cast<float>(lobe[k] * h * h / 4.0 / M_PI);
  }
  c.prop.reset_steps();
  f.prop.reset_steps();
  auto fill_ghosts = [&] {
    LpvGrid& g = f.prop.current();
    for (std::uint32_t z = 0; z < nzf; ++z)
      for (std::uint32_t y = 0; y < nf; ++y)
        for (std::uint32_t x = 0; x < nf; ++x) {
          if (x != 0 && y != 0 && z != 0 && x + 1 != nf && y + 1 != nf && z + 1 != nzf) continue;
          // The coarse cell holding this fine cell (fine i - 1 of the region: coarse lo + (i - 1) / 2).
          const auto cx = static_cast<std::int64_t>(lo) + (static_cast<std::int64_t>(x) - 1 + 2) / 2 - 1;
          const auto cy = static_cast<std::int64_t>(lo) + (static_cast<std::int64_t>(y) - 1 + 2) / 2 - 1;
          const auto cz = (static_cast<std::int64_t>(z) - 1 + 2) / 2 - 1;
          const bool in = cx >= 0 && cy >= 0 && cz >= 0 && cx < n && cy < n && cz < nzc;
          for (int k = 0; k < 4; ++k)
            g.at(k, x, y, z) = in ? c.prop.current().at(k, static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cy),
                                                         static_cast<std::uint32_t>(cz)) / 8.0f
                                  : 0.0f;
        }
  };
  auto restrict_to_coarse = [&] {
    LpvGrid& g = c.prop.current();
    const LpvGrid& fg = f.prop.current();
    for (std::uint32_t z = 0; z < nzc; ++z)
      for (std::uint32_t y = lo; y < lo + m; ++y)
        for (std::uint32_t x = lo; x < lo + m; ++x)
          for (int k = 0; k < 4; ++k) {
            float s = 0;
            for (std::uint32_t d = 0; d < 8; ++d)
              s += fg.at(k, 1 + 2 * (x - lo) + (d & 1), 1 + 2 * (y - lo) + ((d >> 1) & 1), 1 + 2 * z + ((d >> 2) & 1));
            g.at(k, x, y, z) = s;
          }
  };
  for (std::uint32_t s = 0; s < coarse_steps; ++s) {
    fill_ghosts();
    f.prop.step();
    fill_ghosts();
    f.prop.step();
    c.prop.step();
    restrict_to_coarse();
  }
  const double t_exit = fresnel_transmittance(std::cos(kViewDeg * M_PI / 180.0), ch.eta);
  // The slab's centre is fine cell m (+1 ghost) across; its top fine layer is 2 slab - 1 (+1).
  const double v = crossing(f, m + 1, m + 1, 2 * slab, t_exit);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return {v, ms, coarse_steps};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: brume-sslpv-cascade <mc_reference.json> <out.md> [N]\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  const nlohmann::json mc = in ? nlohmann::json::parse(in, nullptr, false) : nlohmann::json();
  if (mc.is_discarded() || !mc.contains("materials") || !mc["materials"].contains("marble")) {
    std::fprintf(stderr, "brume-sslpv-cascade: %s: no materials.marble\n", argv[1]);
    return 1;
  }
  const std::uint32_t n = argc > 3 ? static_cast<std::uint32_t>(std::atoi(argv[3])) : 32u;
  if (n < 8 || n > 128 || n % 4 != 0) {
    std::fprintf(stderr, "brume-sslpv-cascade: N = %u: must be a multiple of 4 in 8..128\n", n);
    return 2;
  }
  std::string md = "# SSLPV cascades on the slab: coarse + fine against one coarse and one fine grid\n\n";
  md += "Made by `brume-sslpv-cascade " + std::string(argv[1]) + " " + argv[2] + " " + std::to_string(n) +
        "` (modules/sslpv/tools/sslpv_cascade_main.cpp says how the grids are coupled). Marble, crossing readout, "
        "skip 0, pi L per entering flux at the slab's centre against the Monte Carlo's pi L45; times are this "
        "process's single-threaded wall time.\n\n";
  md += "| channel | MC | coarse N | err | fine 2N | err | cascade N + N/2 refined | err | cascade vs fine | coarse ms | fine ms | cascade ms |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const char* keys[3] = {"R", "G", "B"};
  for (int i = 0; i < 3; ++i) {
    const auto& j = mc["materials"]["marble"].at(keys[i]);
    const Channel ch{j.at("sigma_a_per_mm").get<double>(), j.at("sigma_s_prime_per_mm").get<double>(),
                     j.at("eta").get<double>(), j.at("slab").at("reflectance_cone").get<double>()};
    // Steps: enough for the fine grid to converge (brume-sslpv-slab-steady: 832 at 64 cells); the
    // coarse grid and the cascade take half as many coarse steps for the same distance.
    const std::uint32_t fine_steps = 26 * n;
    const Run c = single(ch, n, fine_steps / 2), f = single(ch, 2 * n, fine_steps), k = cascade(ch, n, fine_steps / 2);
    char row[400];
    std::snprintf(row, sizeof row, "| %s | %.3f | %.3f | %+.1f%% | %.3f | %+.1f%% | %.3f | %+.1f%% | %+.2f%% | %.0f | %.0f | %.0f |\n",
                  keys[i], ch.mc, c.value, 100 * (c.value / ch.mc - 1), f.value, 100 * (f.value / ch.mc - 1), k.value,
                  100 * (k.value / ch.mc - 1), 100 * (k.value / f.value - 1), c.ms, f.ms, k.ms);
    md += row;
    std::fputs(row, stdout);
    std::fflush(stdout);
  }
  std::ofstream out(argv[2]);
  out << md;
  return out ? 0 : 1;
}

// brume-sslpv-slab-steady: the converged (steady-state) exit radiance of SSLPV's CPU core on the
// Monte Carlo's slab, against grid resolution, for two readouts and two per-step absorptions.
//
// Why: the module's readout takes the accumulation Sum_k g_k of the cell half a cell inside the
// surface as the radiance of an area light, (1/pi) Int_hemi I dw / dx^2. Sum_k g_k counts a packet
// once for every step it spends in the cell, so it is a path-length (fluence) estimate; turning it
// into exitance needs the diffusion boundary relation, which the grid's one-cell boundary layer does
// not obey. The flux a step carries out of the object is counted exactly once instead: with
// LpvMedium::remove_outside the empty cell beside a surface cell receives what crosses that face and
// passes none of it on, so its accumulated flux / dx^2 is the exitance of that face (the crossing
// readout). Independently, the step itself: when dx >> 1/sigma_s' a step fully isotropises band 1, so
// the grid is a random walk of one cell per step, diffusion coefficient dx^2/6 per step; the medium's
// is 1/(3 sigma_s') per unit path, so a step stands for a path of sigma_s' dx^2 / 2, not dx. The
// "diffusive" absorption uses exp(-sigma_a l) with l = dx max(1, sigma_s' dx / 2).
//
// The case: a slab 60 mm thick, 200 mm wide (the compare tool's), cubic cells of 200 / N mm, N x N
// x (slab + 1 air) cells, the slab's top face on a cell face; E = 1 entering at normal incidence
// over the whole face: a clamped cosine lobe about -z of flux dx^2 in every top cell. Read at the
// central column, pi L with the exit Fresnel T(20 deg) (the compare tool's 20 deg view), against the
// Monte Carlo's per-entering-flux pi L over the 45 deg cone (mc_reference.json). Runs to
// convergence: until 64 more steps change no readout by more than 1e-5 relative (at most 8192).
//
//   brume-sslpv-slab-steady <mc_reference.json> <out.md> [N ...]   (default N: 16 32 64)
#include <algorithm>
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

struct Readout {
  double hemi = 0;      // pi L from (1/pi) Int_hemi I dw / dx^2 of the top slab cell (the module's)
  double crossing = 0;  // pi L from the flux into the air cell above, / dx^2
  double exited = 0;    // everything that crossed into air, per injected flux
  std::uint32_t steps = 0;
};

Readout run(const Channel& ch, std::uint32_t n, bool diffusive) {
  const double dx = kWidthMm / n;
  const auto slab = static_cast<std::uint32_t>(std::lround(kThickMm / dx));
  const GridDims d{n, n, slab + 1};
  const double path = diffusive ? dx * std::max(1.0, ch.sigma_s_prime * dx / 2.0) : dx;
  const double s = 1.0 - std::exp(-ch.sigma_s_prime * dx);
  auto m = LpvMedium::homogeneous(d, {ch.sigma_a * path / dx, s, 0.0}, dx);
  if (!m) std::abort();
  std::vector<std::uint8_t> occ(d.cells());
  for (std::size_t i = 0; i < occ.size(); ++i) occ[i] = i / (std::size_t{n} * n) < slab;
  if (!m->remove_outside(occ).ok()) std::abort();
  auto p = LpvPropagator::create(std::move(*m), {.skip = 0});
  if (!p) std::abort();
  const Sh2 lobe = sh2_clamped_cosine({0.0, 0.0, -1.0});
  for (std::uint32_t y = 0; y < n; ++y)
    for (std::uint32_t x = 0; x < n; ++x)
      for (int k = 0; k < 4; ++k) p->current().at(k, x, y, slab - 1) = static_cast<float>(lobe[k] * dx * dx / M_PI);
  p->reset_steps();
  const double t_exit = fresnel_transmittance(std::cos(kViewDeg * M_PI / 180.0), ch.eta);
  const std::uint32_t c = n / 2;
  auto read = [&] {
    const LpvGrid& a = p->accumulated();
    Readout r;
    Sh2 top{};
    for (int k = 0; k < 4; ++k) top[k] = a.at(k, c, c, slab - 1);
    r.hemi = M_PI * t_exit * sh2_exit_factor(top, {0.0, 0.0, 1.0}) / (dx * dx);
    const double flux_air = 2.0 * std::sqrt(M_PI) * a.at(0, c, c, slab);
    r.crossing = t_exit * flux_air / (dx * dx);
    double air = 0;
    for (std::uint32_t y = 0; y < n; ++y)
      for (std::uint32_t x = 0; x < n; ++x) air += a.at(0, x, y, slab);
    r.exited = 2.0 * std::sqrt(M_PI) * air / (kWidthMm * kWidthMm);
    r.steps = p->steps_done();
    return r;
  };
  Readout last = read();
  while (p->steps_done() < 8192) {
    p->run(64);
    const Readout now = read();
    const bool done = std::fabs(now.hemi - last.hemi) <= 1e-5 * std::fabs(now.hemi) &&
                      std::fabs(now.crossing - last.crossing) <= 1e-5 * std::fabs(now.crossing);
    last = now;
    if (done) break;
  }
  return last;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: brume-sslpv-slab-steady <mc_reference.json> <out.md> [N ...]\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "brume-sslpv-slab-steady: cannot read %s\n", argv[1]);
    return 1;
  }
  const nlohmann::json mc = nlohmann::json::parse(in, nullptr, false);
  if (mc.is_discarded() || !mc.contains("materials")) {
    std::fprintf(stderr, "brume-sslpv-slab-steady: %s: no \"materials\" object\n", argv[1]);
    return 1;
  }
  std::vector<std::uint32_t> res;
  for (int i = 3; i < argc; ++i) res.push_back(static_cast<std::uint32_t>(std::atoi(argv[i])));
  if (res.empty()) res = {16, 32, 64};
  for (std::uint32_t n : res)
    if (n < 4 || n > 256) {
      std::fprintf(stderr, "brume-sslpv-slab-steady: N = %u outside 4..256\n", n);
      return 2;
    }
  std::string md = "# SSLPV's steady state on the slab: readout and step length against grid resolution\n\n";
  md += "Made by `brume-sslpv-slab-steady " + std::string(argv[1]) + " " + std::string(argv[2]);
  for (int i = 3; i < argc; ++i) md += std::string(" ") + argv[i];
  md += "` (modules/sslpv/tools/sslpv_slab_steady_main.cpp says what it computes).\n\n";
  md += "pi L / (entering flux) at the slab's centre, converged, mean over R, G, B of (value / MC - 1); "
        "`hemi`: the module's readout (accumulation of the top cell, (1/pi) Int_hemi I / dx^2); "
        "`crossing`: the flux into the empty cell above / dx^2; `exited`: all light that crossed into air "
        "per injected; per-step absorption `paper` exp(-sigma_a dx) or `diffusive` exp(-sigma_a dx max(1, "
        "sigma_s' dx / 2)).\n\n";
  md += "| material | N | dx mm | absorption | steps | hemi R G B | hemi err | crossing R G B | crossing err | exited R G B | MC R G B |\n";
  md += "|---|---:|---:|---|---:|---|---:|---|---:|---|---|\n";
  for (const auto& [name, mat] : mc["materials"].items()) {
    Channel chs[3];
    const char* keys[3] = {"R", "G", "B"};
    for (int i = 0; i < 3; ++i) {
      const auto& j = mat.at(keys[i]);
      chs[i] = {j.at("sigma_a_per_mm").get<double>(), j.at("sigma_s_prime_per_mm").get<double>(), j.at("eta").get<double>(),
                j.at("slab").at("reflectance_cone").get<double>()};
    }
    for (std::uint32_t n : res)
      for (bool diffusive : {false, true}) {
        Readout r[3];
        for (int i = 0; i < 3; ++i) r[i] = run(chs[i], n, diffusive);
        double eh = 0, ec = 0;
        for (int i = 0; i < 3; ++i) {
          eh += (r[i].hemi / chs[i].mc - 1.0) / 3.0;
          ec += (r[i].crossing / chs[i].mc - 1.0) / 3.0;
        }
        char row[512];
        std::snprintf(row, sizeof row,
                      "| %s | %u | %.3g | %s | %u | %.3f %.3f %.3f | %+.1f%% | %.3f %.3f %.3f | %+.1f%% | %.3f %.3f %.3f | %.3f %.3f %.3f |\n",
                      name.c_str(), n, kWidthMm / n, diffusive ? "diffusive" : "paper",
                      std::max({r[0].steps, r[1].steps, r[2].steps}), r[0].hemi, r[1].hemi, r[2].hemi, 100 * eh,
                      r[0].crossing, r[1].crossing, r[2].crossing, 100 * ec, r[0].exited, r[1].exited, r[2].exited,
                      chs[0].mc, chs[1].mc, chs[2].mc);
        md += row;
        std::fputs(row, stdout);
        std::fflush(stdout);
      }
  }
  std::ofstream out(argv[2]);
  out << md;
  return out ? 0 : 1;
}

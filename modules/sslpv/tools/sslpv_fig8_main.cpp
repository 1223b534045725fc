// brume-sslpv-fig8: the over-dissipation of Borlum et al. 2011's Fig. 8 and the fix
// (LpvMedium::remove_outside), on a sphere in a closed 32^3 grid, for 8, 16, 32 and 64 steps.
//
// The sphere: radius 10 mm at the centre of a 24 mm cube (0.75 mm cells), Jensen et al. 2001's
// marble, green channel (Fig. 5 of their paper: sigma_s' 2.62 /mm, sigma_a 0.0041 /mm; the
// translucent_brdf presets hold the same row, but a module does not link another module), the module's medium conversion (sigma_t := sigma_a,
// s := 1 - exp(-sigma_s' dx), g := 0). A directional light along -z with irradiance E = 1: each
// column (x, y) that meets the sphere injects E dx^2 into its topmost inside cell as a clamped
// cosine lobe about -z (no Fresnel: the same injection with and without the fix). What the table
// gives per step count: the accumulated flux 2 sqrt(pi) sum c00 in the inside cells, in the outside
// cells next to the sphere (the light on its way out) and in the other outside cells (light that has
// left and keeps spreading: what the fix removes), and the mean exit factor over the sphere's surface
// cells (what the render step turns into radiance). Pictures: the accumulation's band 0 in the
// slice y = centre, the four step counts side by side, without (fig8_before.png) and with
// (fig8_after.png) the fix, one scale for all eight panels.
//
//   brume-sslpv-fig8 <out dir>      (writes fig8_before.png, fig8_after.png, fig8.md)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "brume/figure_kit/canvas.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sh2.hpp"

using namespace brume;
using namespace brume::sslpv;

namespace {

constexpr std::uint32_t kN = 32;
constexpr double kRadiusMm = 10.0, kBoxMm = 24.0, kCellMm = kBoxMm / kN;
constexpr double kSigmaSPrimeMm = 2.62, kSigmaAMm = 0.0041;

bool inside(int x, int y, int z) {
  if (x < 0 || y < 0 || z < 0 || x >= static_cast<int>(kN) || y >= static_cast<int>(kN) || z >= static_cast<int>(kN))
    return false;
  const double h = 0.5 * kBoxMm;
  const double px = (x + 0.5) * kCellMm - h, py = (y + 0.5) * kCellMm - h, pz = (z + 0.5) * kCellMm - h;
  return px * px + py * py + pz * pz <= kRadiusMm * kRadiusMm;
}
bool next_to_inside(int x, int y, int z) {
  return inside(x - 1, y, z) || inside(x + 1, y, z) || inside(x, y - 1, z) || inside(x, y + 1, z) ||
         inside(x, y, z - 1) || inside(x, y, z + 1);
}

struct Row {
  std::uint32_t steps;
  bool fix;
  double in, shell, far, exit_mean;
  std::vector<float> slice;  // kN x kN, band 0 of the accumulation at y = kN / 2
};

Row run(std::uint32_t steps, bool fix, double sigma_a_mm, double sigma_s_mm) {
  const GridDims d{kN, kN, kN};
  const double s = 1.0 - std::exp(-sigma_s_mm * kCellMm);
  auto m = LpvMedium::homogeneous(d, {sigma_a_mm, s, 0.0}, kCellMm);
  if (!m) std::abort();
  std::vector<std::uint8_t> occ(d.cells());
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < kN; ++z)
    for (std::uint32_t y = 0; y < kN; ++y)
      for (std::uint32_t x = 0; x < kN; ++x, ++i) occ[i] = inside(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z));
  if (fix && !m->remove_outside(occ).ok()) std::abort();
  auto p = LpvPropagator::create(std::move(*m));
  if (!p) std::abort();
  // E dx^2 per lit column, as a clamped cosine lobe (flux pi per unit) about -z.
  const Sh2 lobe = sh2_clamped_cosine({0.0, 0.0, -1.0});
  const double flux = kCellMm * kCellMm;
  for (std::uint32_t y = 0; y < kN; ++y)
    for (std::uint32_t x = 0; x < kN; ++x)
      for (int z = static_cast<int>(kN) - 1; z >= 0; --z)
        if (inside(static_cast<int>(x), static_cast<int>(y), z)) {
          for (int k = 0; k < 4; ++k)
            p->current().at(k, x, y, static_cast<std::uint32_t>(z)) = static_cast<float>(lobe[k] * flux / M_PI);
          break;
        }
  p->reset_steps();
  p->run(steps);
  const LpvGrid& a = p->accumulated();
  Row r{steps, fix, 0, 0, 0, 0, std::vector<float>(kN * kN)};
  double exit_sum = 0.0;
  int surface = 0;
  const double h = 0.5 * kBoxMm;
  for (std::uint32_t z = 0; z < kN; ++z)
    for (std::uint32_t y = 0; y < kN; ++y)
      for (std::uint32_t x = 0; x < kN; ++x) {
        const int xi = static_cast<int>(x), yi = static_cast<int>(y), zi = static_cast<int>(z);
        const double f = 2.0 * std::sqrt(M_PI) * static_cast<double>(a.at(0, x, y, z));
        if (inside(xi, yi, zi)) {
          r.in += f;
          if (!(inside(xi - 1, yi, zi) && inside(xi + 1, yi, zi) && inside(xi, yi - 1, zi) && inside(xi, yi + 1, zi) &&
                inside(xi, yi, zi - 1) && inside(xi, yi, zi + 1))) {
            const double px = (x + 0.5) * kCellMm - h, py = (y + 0.5) * kCellMm - h, pz = (z + 0.5) * kCellMm - h;
            const double l = std::sqrt(px * px + py * py + pz * pz);
            const Sh2 c{a.at(0, x, y, z), a.at(1, x, y, z), a.at(2, x, y, z), a.at(3, x, y, z)};
            exit_sum += sh2_exit_factor(c, {px / l, py / l, pz / l});
            ++surface;
          }
        } else if (next_to_inside(xi, yi, zi)) {
          r.shell += f;
        } else {
          r.far += f;
        }
        if (y == kN / 2) r.slice[(kN - 1 - z) * kN + x] = a.at(0, x, y, z);
      }
  r.exit_mean = exit_sum / surface;
  return r;
}

void picture(const std::vector<Row>& rows, bool fix, float scale, const std::string& path) {
  constexpr int kPx = 4, kGap = 6, kLabel = 12;
  const int w = 4 * static_cast<int>(kN) * kPx + 3 * kGap, hgt = static_cast<int>(kN) * kPx + kLabel;
  figure_kit::Canvas c(w, hgt, {20, 20, 20, 255});
  int panel = 0;
  for (const Row& r : rows) {
    if (r.fix != fix) continue;
    const int x0 = panel * (static_cast<int>(kN) * kPx + kGap);
    c.draw_text(x0 + 2, 2, std::to_string(r.steps) + " steps", {230, 230, 230, 255});
    for (std::uint32_t j = 0; j < kN; ++j)
      for (std::uint32_t i = 0; i < kN; ++i) {
        // Square root of the band 0 against one scale: the halo outside the sphere stays visible.
        const float v = std::sqrt(std::clamp(r.slice[j * kN + i] / scale, 0.0f, 1.0f));
        const auto g = static_cast<std::uint8_t>(std::lround(255.0f * v));
        const bool in = inside(static_cast<int>(i), static_cast<int>(kN / 2), static_cast<int>(kN - 1 - j));
        const figure_kit::Rgba8 col = in ? figure_kit::Rgba8{static_cast<std::uint8_t>(g * 3 / 4), g, static_cast<std::uint8_t>(g * 3 / 4), 255}
                                         : figure_kit::Rgba8{g, static_cast<std::uint8_t>(g / 2), static_cast<std::uint8_t>(g / 4), 255};
        c.fill_rect(x0 + static_cast<int>(i) * kPx, kLabel + static_cast<int>(j) * kPx, x0 + static_cast<int>(i + 1) * kPx,
                    kLabel + static_cast<int>(j + 1) * kPx, col);
      }
    ++panel;
  }
  if (auto st = c.write_png(path); !st.ok()) {
    std::fprintf(stderr, "%s\n", st.error().message.c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: brume-sslpv-fig8 <out dir>\n");
    return 2;
  }
  const std::string out = argv[1];
  const double sa = kSigmaAMm, ss = kSigmaSPrimeMm;
  std::vector<Row> rows;
  for (const bool fix : {false, true})
    for (const std::uint32_t steps : {8u, 16u, 32u, 64u}) rows.push_back(run(steps, fix, sa, ss));
  float scale = 0.0f;
  for (const Row& r : rows)
    for (float v : r.slice) scale = std::max(scale, v);
  picture(rows, false, scale, out + "/fig8_before.png");
  picture(rows, true, scale, out + "/fig8_after.png");
  // Injected flux: E dx^2 per lit column.
  int columns = 0;
  for (std::uint32_t y = 0; y < kN; ++y)
    for (std::uint32_t x = 0; x < kN; ++x)
      for (std::uint32_t z = 0; z < kN; ++z)
        if (inside(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z))) {
          ++columns;
          break;
        }
  const double injected = columns * kCellMm * kCellMm;
  std::ofstream md(out + "/fig8.md");
  md << "# SSLPV over-dissipation (Borlum et al. 2011, Fig. 8) and the fix\n\n"
     << "`brume-sslpv-fig8 docs/sslpv` (modules/sslpv/tools/sslpv_fig8_main.cpp): a 10 mm sphere in a closed 32^3 grid of "
     << kCellMm << " mm cells, Jensen marble green (sigma_a " << sa << " /mm, sigma_s' " << ss
     << " /mm), lit from +z (E = 1, " << injected << " mm^2 of flux injected into the top cells), skip 2. "
     << "Accumulated flux (2 sqrt(pi) sum c00, in units of the injected flux): inside the sphere, in the "
     << "outside cells next to it, in the other outside cells; and the mean exit factor K over the sphere's surface cells.\n\n"
     << "| steps | fix | inside | next to it | far outside | mean K at the surface |\n|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    char line[256];
    std::snprintf(line, sizeof line, "| %u | %s | %.4f | %.4f | %.4f | %.4e |\n", r.steps, r.fix ? "on" : "off",
                  r.in / injected, r.shell / injected, r.far / injected, r.exit_mean);
    md << line;
    std::fputs(line, stdout);
  }
  return 0;
}

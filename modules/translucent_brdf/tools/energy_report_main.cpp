// brume-translucent-energy-report: how the image-space dipole gather's integral of the kernel
// converges to Rd_total on a flat translucent plane as samples grow, for the paper's Table 1
// materials; writes a markdown table and a log-log plot.
//
//   brume-translucent-energy-report OUT_DIR   (writes OUT_DIR/energy_vs_samples.{md,png})
//
// Columns (relative error against the exact value, green channel, lengths in mm):
//   uniform, pitch 0     plane_gather with E = 1 sampled at the aimed points: exact by construction
//   uniform, pitch h     the same, each sample snapped to the nearest pixel centre of side h
//   half-lit, pitch 0    E = 1 for x > -1 mm, 0 beyond: the gathering point 1 mm inside a shadow
//                        edge; the exact value Rd_total - integral over the dark side of Rd dA by
//                        quadrature (2 acos(x0 / r) r Rd(r) dr, Gauss-Legendre in ln r)
//   area pattern         dipole_sample_pattern (annulus-area weights, 99.9% of the mass) with E = 1
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "brume/figure_kit/canvas.hpp"
#include "brume/math/gauss_legendre.hpp"
#include "brume/translucent_brdf/dipole.hpp"
#include "brume/translucent_brdf/dipole_plane_gather.hpp"
#include "brume/translucent_brdf/dipole_sample_pattern.hpp"
#include "brume/scene/translucent_presets.hpp"

namespace {

using namespace brume;
using namespace brume::translucent_brdf;
using figure_kit::Canvas;
using figure_kit::Rgba8;

constexpr double kPi = 3.14159265358979323846;
constexpr double kEdgeMm = 1.0;
constexpr std::array kN = {1, 2, 4, 8, 16, 32, 64, 128, 256, 1024, 4096};
constexpr std::array kPitchMm = {0.25, 1.0};

// integral over the dark half-plane x < -x0 of Rd dA: r from x0 to infinity, chord angle 2 acos(x0/r).
double dark_side(const DipoleCoefficients& c, double x0) {
  static const math::GaussLegendreRule gl = math::gauss_legendre_rule(20);
  const double t0 = std::log(x0), t1 = std::log(x0 + 60.0 / std::max(c.sigma_tr, 1e-9) + 1e4 * c.zv);
  const int panels = 600;
  const double h = (t1 - t0) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
      const double r = std::exp(t0 + p * h + 0.5 * h * (gl.nodes[i] + 1.0));
      sum += 0.5 * h * gl.weights[i] * 2.0 * std::acos(std::min(1.0, x0 / r)) * r * dipole_rd(c, r) * r;
    }
  return sum;
}

struct Row {
  int n;
  double uniform0;
  std::array<double, kPitchMm.size()> uniform_px;
  double half_lit;
  double pattern;
};

struct Study {
  std::string name;
  DipoleMaterial m;
  std::vector<Row> rows;
};

double rel(double got, double want) { return std::fabs(got - want) / want; }

Study run(const scene::TranslucentPresetRow& row) {
  Study s{std::string(row.name), {row.sigma_s_prime_per_mm[1], row.sigma_a_per_mm[1], row.eta}, {}};
  const DipoleCoefficients c = dipole_coefficients(s.m);
  const double total = dipole_rd_total(c);
  const double half_exact = total - dark_side(c, kEdgeMm);
  const double max_r = dipole_sample_radius(c, 0.999);
  const double within = dipole_rd_within(c, max_r);
  for (int n : kN) {
    Row r{n, 0.0, {}, 0.0, 0.0};
    r.uniform0 = rel(plane_gather(c, n, 0.0, [](double, double) { return 1.0; }), total);
    for (std::size_t p = 0; p < kPitchMm.size(); ++p)
      r.uniform_px[p] = rel(plane_gather(c, n, kPitchMm[p], [](double, double) { return 1.0; }), total);
    r.half_lit = rel(plane_gather(c, n, 0.0, [](double x, double) { return x > -kEdgeMm ? 1.0 : 0.0; }), half_exact);
    r.pattern = rel(pattern_kernel_integral(c, *dipole_sample_pattern(s.m, n, max_r)), within);
    s.rows.push_back(r);
  }
  return s;
}

void write_md(const std::vector<Study>& studies, const std::filesystem::path& path) {
  std::ofstream md(path);
  md << "# Energy of the image-space dipole gather against the number of samples\n\n"
     << "Regenerate: `build/release/modules/translucent_brdf/brume-translucent-energy-report docs/translucent_brdf`\n"
     << "(also writes energy_vs_samples.png). A flat translucent plane seen head-on; the green channel of each\n"
     << "Table 1 material of Wang et al. (sigma in 1/mm, eta 1.3, lengths in mm). Each entry is the relative error\n"
     << "of the gather's integral of the kernel against the exact value.\n\n"
     << "- **uniform, pitch 0**: `plane_gather` (stratified radii u = (k + 0.5)/N through `dipole_sample_radius`,\n"
     << "  golden-angle turns, weights Rd_total / Rd(r_k)) under E = 1, against Rd_total. Zero up to rounding for\n"
     << "  every N: the weights are the inverse density of the radii, so each sample returns Rd_total exactly.\n"
     << "- **uniform, pitch h**: the same with each sample snapped to the nearest pixel centre (side h mm), the\n"
     << "  distance rebuilt from that centre. The error is the pixels' bias; it does not fall with N.\n"
     << "- **half-lit**: E = 1 for x > -1 mm and 0 beyond (1 mm inside a shadow edge), against Rd_total minus the\n"
     << "  dark side's integral of Rd by quadrature. This is where N matters.\n"
     << "- **area pattern**: `dipole_sample_pattern` (equal-mass annuli to 99.9% of the mass, annulus-area weights,\n"
     << "  Rd at the median radius) under E = 1, against the mass inside its radius (midpoint rule in the CDF).\n\n";
  for (const Study& s : studies) {
    const DipoleCoefficients c = dipole_coefficients(s.m);
    char head[256];
    std::snprintf(head, sizeof head,
                  "## %s (green: sigma_s' %.4g, sigma_a %.4g /mm; zr %.3g mm, Rd_total %.4f)\n\n", s.name.c_str(),
                  s.m.sigma_s_prime, s.m.sigma_a, c.zr, dipole_rd_total(c));
    md << head << "| N | uniform, pitch 0 | uniform, pitch 0.25 mm | uniform, pitch 1 mm | half-lit | area pattern |\n"
       << "|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& r : s.rows) {
      char line[256];
      std::snprintf(line, sizeof line, "| %d | %.2e | %.2e | %.2e | %.2e | %.2e |\n", r.n, r.uniform0, r.uniform_px[0],
                    r.uniform_px[1], r.half_lit, r.pattern);
      md << line;
    }
    md << "\n";
  }
}

void line(Canvas& cv, double x0, double y0, double x1, double y1, Rgba8 col, int thick) {
  const int steps = static_cast<int>(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::lround(x0 + (x1 - x0) * t)), y = static_cast<int>(std::lround(y0 + (y1 - y0) * t));
    cv.fill_rect(x - thick / 2, y - thick / 2, x - thick / 2 + thick, y - thick / 2 + thick, col);
  }
}

Status write_png(const std::vector<Study>& studies, const std::filesystem::path& path) {
  const int panel_w = 420, panel_h = 300, margin = 50;
  Canvas cv(2 * panel_w, 2 * panel_h + 40, Rgba8{255, 255, 255, 255});
  const Rgba8 black{0, 0, 0, 255}, grey{215, 215, 215, 255};
  const std::array<Rgba8, 4> col = {Rgba8{200, 40, 40, 255}, Rgba8{40, 90, 200, 255}, Rgba8{30, 150, 60, 255},
                                    Rgba8{150, 60, 170, 255}};
  const double lo = -6.0, hi = 1.0;  // log10 relative error
  for (std::size_t si = 0; si < studies.size() && si < 4; ++si) {
    const Study& s = studies[si];
    const int ox = static_cast<int>(si % 2) * panel_w, oy = static_cast<int>(si / 2) * panel_h;
    const double x0 = ox + margin, x1 = ox + panel_w - 15, y0 = oy + panel_h - 30, y1 = oy + 25;
    auto px = [&](int n) { return x0 + (x1 - x0) * std::log2(static_cast<double>(n)) / std::log2(4096.0); };
    auto py = [&](double e) {
      return y0 + (y1 - y0) * (std::clamp(std::log10(std::max(e, 1e-12)), lo, hi) - lo) / (hi - lo);
    };
    for (int k = static_cast<int>(lo); k <= static_cast<int>(hi); ++k) {
      line(cv, x0, py(std::pow(10.0, k)), x1, py(std::pow(10.0, k)), grey, 1);
      cv.draw_text(ox + 5, static_cast<int>(py(std::pow(10.0, k))) - 3, "1E" + std::to_string(k), black);
    }
    for (int n : {1, 16, 256, 4096}) {
      line(cv, px(n), y0, px(n), y1, grey, 1);
      cv.draw_text(static_cast<int>(px(n)) - 6, static_cast<int>(y0) + 6, std::to_string(n), black);
    }
    line(cv, x0, y0, x1, y0, black, 1);
    line(cv, x0, y0, x0, y1, black, 1);
    cv.draw_text(ox + margin, oy + 8, s.name + " (GREEN): REL. ERROR VS N", black);
    for (std::size_t i = 0; i + 1 < s.rows.size(); ++i) {
      const Row& a = s.rows[i];
      const Row& b = s.rows[i + 1];
      line(cv, px(a.n), py(a.half_lit), px(b.n), py(b.half_lit), col[0], 3);
      line(cv, px(a.n), py(a.uniform_px[0]), px(b.n), py(b.uniform_px[0]), col[1], 2);
      line(cv, px(a.n), py(a.uniform_px[1]), px(b.n), py(b.uniform_px[1]), col[2], 2);
      line(cv, px(a.n), py(a.pattern), px(b.n), py(b.pattern), col[3], 2);
    }
  }
  const int ly = 2 * panel_h + 12;
  const char* labels[] = {"HALF-LIT, PITCH 0", "UNIFORM, PITCH 0.25MM", "UNIFORM, PITCH 1MM", "AREA PATTERN"};
  int lx = 20;
  for (std::size_t i = 0; i < 4; ++i) {
    cv.fill_rect(lx, ly, lx + 20, ly + 6, col[i]);
    lx += 26 + cv.draw_text(lx + 26, ly - 1, labels[i], black) + 20;
  }
  cv.draw_text(20, ly + 14, "UNIFORM, PITCH 0 IS EXACT (ROUNDING ONLY) AT EVERY N: NOT DRAWN", black);
  return cv.write_png(path.string());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: brume-translucent-energy-report OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out(argv[1]);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  std::vector<Study> studies;
  for (const char* name : {"Sphere", "Dinosaur", "Bunny", "Dragon"}) studies.push_back(run(*scene::find_translucent_preset_row(name)));
  write_md(studies, out / "energy_vs_samples.md");
  const Status st = write_png(studies, out / "energy_vs_samples.png");
  if (!st.ok()) {
    std::fprintf(stderr, "brume-translucent-energy-report: %s\n", st.error().message.c_str());
    return 1;
  }
  std::printf("wrote %s and %s\n", (out / "energy_vs_samples.md").c_str(), (out / "energy_vs_samples.png").c_str());
  return 0;
}

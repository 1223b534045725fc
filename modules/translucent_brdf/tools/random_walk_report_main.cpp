// brume-translucent-random-walk-report: the dipole against the subsurface random walk
// (tools/subsurface_mc), and the random walk's sphere under a directional light, as markdown.
//
//   brume-translucent-random-walk-report OUT.md [PHOTONS]   (default 200000 photons per run)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "brume/subsurface_mc/albedo_problem.hpp"
#include "brume/subsurface_mc/random_walk.hpp"
#include "brume/translucent_brdf/dipole.hpp"
#include "brume/scene/translucent_presets.hpp"

namespace {

using namespace brume;
using namespace brume::translucent_brdf;
using namespace brume::subsurface_mc;

std::string fmt_row(const char* f, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: brume-translucent-random-walk-report OUT.md [PHOTONS]\n");
    return 2;
  }
  const std::uint64_t photons = argc == 3 ? std::strtoull(argv[2], nullptr, 10) : 200000;
  std::ofstream md(argv[1]);
  md << "# The dipole against a Monte Carlo random walk of subsurface transport\n\n"
     << "Regenerate: `build/release/modules/translucent_brdf/brume-translucent-random-walk-report "
        "docs/translucent_brdf/random_walk_vs_dipole.md "
     << photons << "`\n\n"
     << "The random walk is `brume_subsurface_mc` (tools/subsurface_mc): analogue Monte Carlo, exponential free paths,\n"
     << "HG scattering, Fresnel reflection/refraction at every boundary hit. Reflectances count the light that\n"
     << "entered (the beam's entry reflection is left out, as the dipole's Rd leaves it out). `+-` is one standard\n"
     << "error (" << photons << " photons per run). Every run uses seed 1, so the rows share their random numbers\n"
     << "and their errors are correlated (section 1's mostly positive walk - exact); eight other seeds of 1e5\n"
     << "photons each at albedo 0.5 and 0.9 put the combined walk within -0.9 and +0.1 sigma of the exact value.\n\n";

  md << "## 1. Isotropic scattering, index-matched boundary: walk and dipole against the exact albedo problem\n\n"
     << "Exact: A(1) = 1 - H(1) sqrt(1 - albedo), Chandrasekhar's H by `chandrasekhar_h`. Dipole: sigma_s' = albedo,\n"
     << "sigma_a = 1 - albedo, eta = 1 (its Fdr fit gives 0.0016 there, not 0).\n\n"
     << "| albedo | exact A(1) | walk | walk - exact (sigma) | dipole Rd_total | dipole rel. error |\n"
     << "|---:|---:|---:|---:|---:|---:|\n";
  for (double a : {0.3, 0.5, 0.8, 0.9, 0.95, 0.99, 0.999}) {
    SlabSettings s;
    s.photons = photons;
    const SlabResult r = *walk_slab({a, 1.0 - a, 0.0, 1.0}, s);
    const double exact = isotropic_plane_albedo(a, 1.0);
    const double dip = dipole_rd_total(DipoleMaterial{a, 1.0 - a, 1.0});
    md << fmt_row("| %.3f | %.5f | %.5f +- %.5f | %+.1f | %.5f | %+.3f |\n", a, exact, r.reflectance,
                  r.reflectance_std_error, (r.reflectance - exact) / r.reflectance_std_error, dip, dip / exact - 1.0);
  }

  md << "\n## 2. The paper's Table 1 materials (eta 1.3): random walk against the dipole's Rd_total\n\n"
     << "g = 0 walks sigma_s = sigma_s'; g = 0.9 walks sigma_s = sigma_s' / 0.1 (the similarity relation the\n"
     << "dipole rests on). Units 1/mm; the totals are unit-free.\n\n"
     << "| material | ch | sigma_s' | sigma_a | alpha' | dipole | walk g = 0 | dipole / walk - 1 | walk g = 0.9 | dipole / walk - 1 |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const char* ch_name[] = {"R", "G", "B"};
  for (const char* name : {"Sphere", "Dinosaur", "Bunny", "Dragon"}) {
    const scene::TranslucentPresetRow row = *scene::find_translucent_preset_row(name);
    for (std::size_t c = 0; c < 3; ++c) {
      const DipoleMaterial m{row.sigma_s_prime_per_mm[c], row.sigma_a_per_mm[c], row.eta};
      const double dip = dipole_rd_total(m);
      SlabSettings s;
      s.photons = photons;
      const SlabResult w0 = *walk_slab({m.sigma_s_prime, m.sigma_a, 0.0, m.eta}, s);
      const SlabResult w9 = *walk_slab({m.sigma_s_prime / 0.1, m.sigma_a, 0.9, m.eta}, s);
      md << fmt_row("| %s | %s | %.4g | %.4g | %.5f | %.4f | %.4f +- %.4f | %+.3f | %.4f +- %.4f | %+.3f |\n", name,
                    ch_name[c], m.sigma_s_prime, m.sigma_a, dipole_coefficients(m).alpha_prime, dip, w0.reflectance,
                    w0.reflectance_std_error, dip / w0.reflectance - 1.0, w9.reflectance, w9.reflectance_std_error,
                    dip / w9.reflectance - 1.0);
    }
  }

  {
    const scene::TranslucentPresetRow row = *scene::find_translucent_preset_row("Sphere");
    const DipoleMaterial m{row.sigma_s_prime_per_mm[1], row.sigma_a_per_mm[1], row.eta};
    SlabSettings s;
    s.photons = photons;
    s.r_max = 10.0;
    s.r_bins = 40;
    const SlabResult w = *walk_slab({m.sigma_s_prime, m.sigma_a, 0.0, m.eta}, s);
    md << "\n## 3. Radial profile: Sphere (green), Rd(r) in 1/mm^2, walk (g = 0) against the dipole\n\n"
       << "Walk: the flux fraction leaving through each 0.25 mm annulus over its area.\n\n"
       << "| r (mm) | walk | dipole | dipole / walk - 1 |\n|---:|---:|---:|---:|\n";
    for (std::size_t b = 0; b < w.rd_r.size(); b += (b < 8 ? 1 : 4)) {
      // The annulus average of the dipole, by the closed-form mass between its radii.
      const DipoleCoefficients k = dipole_coefficients(m);
      const double r0 = w.r_mid[b] - 0.125, r1 = w.r_mid[b] + 0.125;
      const double dip = (dipole_rd_within(k, r1) - dipole_rd_within(k, r0)) / (3.14159265358979323846 * (r1 * r1 - r0 * r0));
      md << fmt_row("| %.3f | %.4e | %.4e | %+.3f |\n", w.r_mid[b], w.rd_r[b], dip, w.rd_r[b] > 0.0 ? dip / w.rd_r[b] - 1.0 : 0.0);
    }
  }

  md << "\n## 4. A sphere lit by a directional light: radiant exitance against the angle from the light\n\n"
     << "Radius 10 mm, light along -z; exitance per unit incident irradiance in 10-degree bands of the exit point's\n"
     << "polar angle (0 = facing the light). Ground truth for the translucent renderings (Table 1 materials, g = 0).\n\n";
  md << "| theta (deg) | Sphere R | Sphere G | Sphere B | Dinosaur G | Bunny G | Dragon G |\n|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<SphereResult> spheres;
  const std::pair<const char*, std::size_t> runs[] = {{"Sphere", 0}, {"Sphere", 1}, {"Sphere", 2},
                                                       {"Dinosaur", 1}, {"Bunny", 1}, {"Dragon", 1}};
  for (const auto& [name, c] : runs) {
    const scene::TranslucentPresetRow row = *scene::find_translucent_preset_row(name);
    SphereSettings s;
    s.photons = photons / 4;
    s.radius = 10.0;
    spheres.push_back(*walk_sphere({row.sigma_s_prime_per_mm[c], row.sigma_a_per_mm[c], 0.0, row.eta}, s));
  }
  for (std::size_t b = 0; b < spheres[0].exitance.size(); ++b) {
    md << fmt_row("| %.0f |", spheres[0].theta_mid[b] * 180.0 / 3.14159265358979323846);
    for (const SphereResult& r : spheres) md << fmt_row(" %.4f |", r.exitance[b]);
    md << "\n";
  }
  md << "| entry reflection |";
  for (const SphereResult& r : spheres) md << fmt_row(" %.4f |", r.specular);
  md << "\n| left again |";
  for (const SphereResult& r : spheres) md << fmt_row(" %.4f |", r.transmitted_out);
  md << "\n| absorbed |";
  for (const SphereResult& r : spheres) md << fmt_row(" %.4f |", r.absorbed);
  md << "\n";
  std::printf("wrote %s\n", argv[1]);
  return 0;
}

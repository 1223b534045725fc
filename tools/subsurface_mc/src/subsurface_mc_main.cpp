// brume-subsurface-mc: the Monte Carlo references of the shared subsurface cases
// (subsurface_cases.hpp), written as docs/subsurface/mc_reference.{json,md}.
//
//   brume-subsurface-mc OUT_DIR [--sphere-photons N] [--slab-photons N] [--threads T] [--seed S]
//
// Random walk: tools/subsurface_mc, g = 0 with sigma_s = sigma_s' (the similarity relation the
// presets' reduced coefficients imply), per RGB channel, lengths in mm.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "brume/subsurface_mc/random_walk.hpp"
#include "subsurface_cases.hpp"

namespace {

using namespace brume;
using nlohmann::json;

struct Options {
  std::string out_dir;
  std::uint64_t sphere_photons = 2000000, slab_photons = 1000000, seed = 1;
  std::uint32_t threads = 2;
};

bool parse_u64(const char* s, std::uint64_t& v) {
  char* end = nullptr;
  v = std::strtoull(s, &end, 10);
  return end != s && *end == '\0' && v > 0;
}

int usage(const char* why) {
  std::fprintf(stderr,
               "brume-subsurface-mc: %s\nusage: brume-subsurface-mc OUT_DIR [--sphere-photons N] [--slab-photons N] "
               "[--threads T] [--seed S]\n",
               why);
  return 2;
}

std::string cfmt(const char* f, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::uint64_t v = 0;
    if (a.rfind("--", 0) == 0) {
      if (i + 1 >= argc || !parse_u64(argv[i + 1], v)) return usage((a + " needs a positive integer").c_str());
      ++i;
      if (a == "--sphere-photons") o.sphere_photons = v;
      else if (a == "--slab-photons") o.slab_photons = v;
      else if (a == "--seed") o.seed = v;
      else if (a == "--threads" && v <= 256) o.threads = static_cast<std::uint32_t>(v);
      else return usage(("unknown flag or bad value: " + a).c_str());
    } else if (o.out_dir.empty()) {
      o.out_dir = a;
    } else {
      return usage(("unexpected argument " + a).c_str());
    }
  }
  if (o.out_dir.empty()) return usage("OUT_DIR missing");
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return usage(("cannot create " + o.out_dir + ": " + ec.message()).c_str());

  const std::string command = cfmt("brume-subsurface-mc %s --sphere-photons %llu --slab-photons %llu --threads %u --seed %llu",
                                  o.out_dir.c_str(), static_cast<unsigned long long>(o.sphere_photons),
                                  static_cast<unsigned long long>(o.slab_photons), o.threads,
                                  static_cast<unsigned long long>(o.seed));
  const double cone_cos = std::cos(subsurface_cases::kExitConeDeg * 3.14159265358979323846 / 180.0);
  json doc;
  doc["command"] = command;
  doc["settings"] = {{"units", "mm; exitance and radiance per unit incident irradiance"},
                     {"g", 0.0},
                     {"sigma_s", "= sigma_s' (similarity relation)"},
                     {"sphere_radius_mm", subsurface_cases::kSphereRadiusMm},
                     {"theta_bins", subsurface_cases::kThetaBins},
                     {"exit_cone_deg", subsurface_cases::kExitConeDeg},
                     {"sphere_photons", o.sphere_photons},
                     {"slab_photons", o.slab_photons},
                     {"seed", o.seed},
                     {"light", "directional along -z (sphere), normal incidence (slab), E = 1"}};
  std::string md = "# Monte Carlo references of the shared subsurface cases\n\nRegenerate: `build/release/tools/subsurface_mc/" +
                   command + "`\n\n";
  md += "Random walk `brume_subsurface_mc` (analogue, Fresnel boundary, g = 0, sigma_s = sigma_s'), per RGB channel.\n"
        "Sphere: radius 10 mm, light along -z, theta = 0 faces the light. `M` = radiant exitance per unit incident\n"
        "irradiance (all exit directions); `piL45` = pi x the mean radiance of the exits within 45 deg of the normal (what\n"
        "a camera near the normal sees, x pi; equals M for a Lambertian exit); `ss` = the share of single scattering.\n"
        "Slab: fractions of the ENTERING flux (the entry Fresnel reflection left out). +- one standard error.\n\n";
  const char* ch_name[] = {"R", "G", "B"};
  for (const std::string_view name : subsurface_cases::kMaterials) {
    const auto medium = subsurface_cases::case_medium(name);
    if (!medium.ok()) {
      std::fprintf(stderr, "brume-subsurface-mc: %s\n", medium.error().message.c_str());
      return 1;
    }
    json jm;
    std::vector<subsurface_mc::SphereResult> spheres;
    for (std::size_t c = 0; c < 3; ++c) {
      const subsurface_cases::ChannelMedium& cm = (*medium)[c];
      const subsurface_mc::Medium m{cm.sigma_s_prime_per_mm, cm.sigma_a_per_mm, 0.0, cm.eta};
      subsurface_mc::SphereSettings ss;
      ss.photons = o.sphere_photons, ss.seed = o.seed, ss.radius = subsurface_cases::kSphereRadiusMm;
      ss.theta_bins = subsurface_cases::kThetaBins, ss.threads = o.threads, ss.exit_cone_cos = cone_cos;
      auto sphere = subsurface_mc::walk_sphere(m, ss);
      subsurface_mc::SlabSettings sl;
      sl.photons = o.slab_photons, sl.seed = o.seed, sl.threads = o.threads, sl.exit_cone_cos = cone_cos;
      auto slab = subsurface_mc::walk_slab(m, sl);
      if (!sphere.ok() || !slab.ok()) {
        std::fprintf(stderr, "brume-subsurface-mc: %s\n",
                     (!sphere.ok() ? sphere.error() : slab.error()).message.c_str());
        return 1;
      }
      json jc;
      jc["sigma_s_prime_per_mm"] = cm.sigma_s_prime_per_mm, jc["sigma_a_per_mm"] = cm.sigma_a_per_mm, jc["eta"] = cm.eta;
      std::vector<double> deg;
      for (double t : sphere->theta_mid) deg.push_back(t * 180.0 / 3.14159265358979323846);
      jc["sphere"] = {{"theta_mid_deg", deg},
                      {"exitance", sphere->exitance},
                      {"exitance_std_error", sphere->exitance_std_error},
                      {"exitance_single", sphere->exitance_single},
                      {"exitance_cone", sphere->exitance_cone},
                      {"exitance_cone_std_error", sphere->exitance_cone_std_error},
                      {"exitance_cone_single", sphere->exitance_cone_single},
                      {"specular", sphere->specular},
                      {"transmitted_out", sphere->transmitted_out},
                      {"absorbed", sphere->absorbed},
                      {"lost", sphere->lost}};
      jc["slab"] = {{"reflectance", slab->reflectance},
                    {"reflectance_std_error", slab->reflectance_std_error},
                    {"reflectance_single", slab->reflectance_single},
                    {"reflectance_cone", slab->reflectance_cone},
                    {"reflectance_cone_std_error", slab->reflectance_cone_std_error},
                    {"reflectance_cone_single", slab->reflectance_cone_single},
                    {"absorbed", slab->absorbed},
                    {"lost", slab->lost}};
      jm[ch_name[c]] = jc;
      spheres.push_back(*sphere);
      md += cfmt("- %s %s slab: R = %.5f +- %.5f (single %.5f), piL45 = %.5f +- %.5f (single %.5f); lost %.2g\n",
                std::string(name).c_str(), ch_name[c], slab->reflectance, slab->reflectance_std_error,
                slab->reflectance_single, slab->reflectance_cone, slab->reflectance_cone_std_error,
                slab->reflectance_cone_single, slab->lost);
    }
    doc["materials"][std::string(name)] = jm;
    md += "\n### " + std::string(name) + ", sphere\n\n| theta (deg) |";
    for (const char* ch : ch_name) md += cfmt(" M %s | rel. SE | piL45 %s | rel. SE | ss %s |", ch, ch, ch);
    md += "\n|---:|";
    for (int c = 0; c < 3; ++c) md += "---:|---:|---:|---:|---:|";
    md += "\n";
    for (unsigned b = 0; b < subsurface_cases::kThetaBins; ++b) {
      md += cfmt("| %.0f |", spheres[0].theta_mid[b] * 180.0 / 3.14159265358979323846);
      for (const auto& r : spheres) {
        const auto rel = [](double se, double v) { return v > 0.0 ? se / v : 0.0; };
        md += cfmt(" %.4g | %.2f%% | %.4g | %.2f%% | %.3f |", r.exitance[b], 100.0 * rel(r.exitance_std_error[b], r.exitance[b]),
                  r.exitance_cone[b], 100.0 * rel(r.exitance_cone_std_error[b], r.exitance_cone[b]),
                  r.exitance[b] > 0.0 ? r.exitance_single[b] / r.exitance[b] : 0.0);
      }
      md += "\n";
    }
    md += "\n| totals |";
    for (const auto& r : spheres)
      md += cfmt(" specular %.4f, out %.4f, absorbed %.4f, lost %.2g |", r.specular, r.transmitted_out, r.absorbed, r.lost);
    md += "\n\n";
  }
  const std::filesystem::path dir(o.out_dir);
  std::ofstream(dir / "mc_reference.json") << doc.dump(1) << "\n";
  std::ofstream(dir / "mc_reference.md") << md;
  std::printf("wrote %s and %s\n", (dir / "mc_reference.json").c_str(), (dir / "mc_reference.md").c_str());
  return 0;
}

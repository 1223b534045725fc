// brume-subsurface-compare: SSLPV and BRDF-SSS on the shared subsurface cases, rendered on the null
// device through the Renderer, against the Monte Carlo references (brume-subsurface-mc's JSON).
//
//   brume-subsurface-compare --mc docs/subsurface/mc_reference.json --out DIR [--size N] [--threads T]
//                            [--resolutions 16,32,64] [--steps 8,16,32,64] [--set NAME=VALUE ...]
//
// --set passes a module parameter (sslpv.* or translucent-brdf.*, as the sandbox's --set) to every run.
// Writes DIR/STEM.json (every readout and error) and DIR/STEM.md (the tables); --name STEM, default "compare".
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "subsurface_cases.hpp"
#include "subsurface_frame.hpp"
#include "subsurface_metrics.hpp"

namespace {

using namespace brume;
using namespace brume::subsurface_cases;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
const char* const kCh[] = {"R", "G", "B"};

std::string cfmt(const char* f, auto... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, args...);
  return buf;
}

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (end == item.c_str() || *end != '\0' || v <= 0) return {};
    out.push_back(static_cast<int>(v));
  }
  return out;
}

int usage(const std::string& why) {
  std::fprintf(stderr,
               "brume-subsurface-compare: %s\nusage: brume-subsurface-compare --mc MC.json --out DIR [--size N] "
               "[--threads T] [--resolutions 16,32,64] [--steps 8,16,32,64] [--set NAME=VALUE ...] [--name STEM]\n",
               why.c_str());
  return 2;
}

// What a technique's readout is compared with, from the Monte Carlo case of one channel.
enum class Against { total, single, multiple };

std::vector<double> mc_sphere(const json& ch, Against a) {
  const auto cone = ch.at("sphere").at("exitance_cone").get<std::vector<double>>();
  const auto single = ch.at("sphere").at("exitance_cone_single").get<std::vector<double>>();
  std::vector<double> out(cone.size());
  for (std::size_t b = 0; b < cone.size(); ++b)
    out[b] = a == Against::total ? cone[b] : a == Against::single ? single[b] : cone[b] - single[b];
  return out;
}
double mc_slab(const json& ch, Against a) {
  const json& s = ch.at("slab");
  const double cone = s.at("reflectance_cone").get<double>(), single = s.at("reflectance_cone_single").get<double>();
  return a == Against::total ? cone : a == Against::single ? single : cone - single;
}

struct Config {
  Technique technique;
  Against against;
};

}  // namespace

int main(int argc, char** argv) {
  std::string mc_path, out_dir, stem = "compare";
  FrameSettings fs;
  std::vector<int> resolutions = {16, 32, 64}, steps = {8, 16, 32, 64};
  std::vector<std::pair<std::string, std::string>> parameters;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--mc") mc_path = v;
    else if (a == "--out") out_dir = v;
    else if (a == "--name" && !v.empty() && v.find('/') == std::string::npos) stem = v;
    else if (a == "--size" || a == "--threads") {
      const std::vector<int> n = parse_list(v);
      if (n.size() != 1 || n[0] > 1024) return usage(a + " needs one integer in [1, 1024]");
      (a == "--size" ? fs.size : fs.worker_threads) = static_cast<std::uint32_t>(n[0]);
    } else if (a == "--set") {
      const std::size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0) return usage("--set needs NAME=VALUE, got " + v);
      parameters.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--resolutions" || a == "--steps") {
      std::vector<int> n = parse_list(v);
      if (n.empty()) return usage(a + " needs a comma-separated list of positive integers");
      (a == "--resolutions" ? resolutions : steps) = n;
    } else {
      return usage("unknown flag " + a);
    }
  }
  if (mc_path.empty() || out_dir.empty()) return usage("--mc and --out are required");
  std::ifstream mc_file(mc_path);
  if (!mc_file) return usage("cannot read " + mc_path);
  json mc;
  try {
    mc = json::parse(mc_file);
    (void)mc.at("materials").at(std::string(kMaterials[0]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "brume-subsurface-compare: %s: %s\n", mc_path.c_str(), e.what());
    return 1;
  }

  std::vector<Config> configs;
  for (const int r : resolutions)
    for (const int s : steps) {
      Config c{{Technique::Kind::sslpv, r, s, {}, cfmt("SSLPV %d^3, %d steps", r, s), parameters}, Against::total};
      configs.push_back(c);
    }
  auto brdf = [&](const char* label, translucent_brdf::BrdfSssWeights w, Against a) {
    configs.push_back({{Technique::Kind::brdf_sss, 0, 0, w, label, parameters}, a});
  };
  brdf("BRDF-SSS Phong (core Ls+Ld+La)", {1.0, 0.0, 0.0, 1.0, 1.0}, Against::total);
  brdf("BRDF-SSS Lss", {0.0, 1.0, 0.0, 1.0, 0.0}, Against::single);
  brdf("BRDF-SSS Lsm", {0.0, 1.0, 0.0, 0.0, 1.0}, Against::multiple);
  brdf("BRDF-SSS Lcr", {0.0, 0.0, 1.0, 1.0, 1.0}, Against::total);
  brdf("BRDF-SSS Lss+Lsm", {0.0, 1.0, 0.0, 1.0, 1.0}, Against::total);
  brdf("BRDF-SSS sum (Eq. 4, all weights 1)", {}, Against::total);

  std::vector<double> area, theta_deg;
  for (unsigned b = 0; b < kThetaBins; ++b) {
    const double t0 = kPi * b / kThetaBins, t1 = kPi * (b + 1) / kThetaBins;
    area.push_back(std::cos(t0) - std::cos(t1));
    theta_deg.push_back(90.0 * (2 * b + 1) / kThetaBins);
  }

  json doc;
  std::string cmd = "brume-subsurface-compare";
  for (int i = 1; i < argc; ++i) cmd += std::string(" ") + argv[i];
  doc["command"] = cmd;
  doc["mc"] = mc_path;
  doc["readout"] = readout_method();
  doc["frame_size"] = fs.size;
  // rows[config][material] = {"sphere": per channel errors, "slab": per channel relative error}
  std::vector<std::vector<json>> rows(configs.size());
  for (std::size_t ci = 0; ci < configs.size(); ++ci) {
    const Config& cf = configs[ci];
    for (const std::string_view mat_sv : kMaterials) {
      const std::string mat(mat_sv);
      const json& mcm = mc.at("materials").at(mat);
      std::fprintf(stderr, "%s, %s\n", cf.technique.label.c_str(), mat.c_str());
      auto sphere = render_case(Object::sphere, mat, cf.technique, fs);
      auto slab = render_case(Object::slab, mat, cf.technique, fs);
      if (!sphere.ok() || !slab.ok()) {
        std::fprintf(stderr, "brume-subsurface-compare: %s\n", (!sphere.ok() ? sphere.error() : slab.error()).message.c_str());
        return 1;
      }
      json jr;
      jr["material"] = mat;
      std::vector<bool> seen;
      for (const std::uint32_t p : sphere->pixels) seen.push_back(p > 0);
      jr["sphere_pixels"] = sphere->pixels;
      for (std::size_t c = 0; c < 3; ++c) {
        const json& mcc = mcm.at(kCh[c]);
        std::vector<double> v;
        for (const auto& px : sphere->pi_radiance) v.push_back(px[c]);
        const std::vector<double> ref = mc_sphere(mcc, cf.against);
        const BinErrors e = bin_errors(v, ref, area, theta_deg, seen);
        const double eta = mcc.at("eta").get<double>();
        const double t0 = 1.0 - (eta - 1.0) * (eta - 1.0) / ((eta + 1.0) * (eta + 1.0));
        const double slab_v = slab->pi_radiance[0][c] / t0, slab_ref = mc_slab(mcc, cf.against);
        jr[kCh[c]] = {{"sphere_pi_radiance", v},
                      {"sphere_reference", ref},
                      {"sphere_mean_abs_rel", e.mean_abs_rel},
                      {"sphere_bias", e.bias},
                      {"sphere_bias_front", e.bias_front},
                      {"sphere_bias_back", e.bias_back},
                      {"sphere_worst", e.worst},
                      {"sphere_worst_theta_deg", e.worst_theta_deg},
                      {"sphere_bins", e.bins},
                      {"slab_pi_radiance_over_T0", slab_v},
                      {"slab_reference", slab_ref},
                      {"slab_rel_error", slab_ref > 0.0 ? slab_v / slab_ref - 1.0 : 0.0},
                      {"slab_pixels", slab->pixels[0]}};
      }
      rows[ci].push_back(jr);
    }
    json jc;
    jc["label"] = cf.technique.label;
    jc["against"] = cf.against == Against::total ? "total" : cf.against == Against::single ? "single" : "multiple";
    jc["materials"] = rows[ci];
    doc["configs"].push_back(jc);
  }

  // Markdown.
  auto mean3 = [](const json& r, const char* key) {
    return (r.at("R").at(key).get<double>() + r.at("G").at(key).get<double>() + r.at("B").at(key).get<double>()) / 3.0;
  };
  std::string md = "# SSLPV and BRDF-SSS against the Monte Carlo subsurface references\n\n";
  md += "Regenerate: `build/release/tools/subsurface_mc/" + cmd + "`\n\n";
  md += "Reference: `" + mc_path + "` (" + mc.at("command").get<std::string>() + ").\n\n";
  md += "Readout: " + readout_method() + ". Frames " + std::to_string(fs.size) + "x" + std::to_string(fs.size) +
        " on the null device. The SSLPV rows are the frame with the module on less the frame with `sslpv.enabled` off "
        "(the core's lighting of the same pixels); the BRDF-SSS rows are its compose output with the weights that "
        "select the term. Lss is compared with the Monte Carlo's single scattering, Lsm with its multiple "
        "scattering (all - single), the others with all of it. Every figure is the mean over R, G, B.\n\n";
  md += "## Sphere (radius 10 mm, lit along -z): error per polar-angle bin\n\n"
        "`mean` = mean |T/MC - 1| over the bins with MC >= 0.5% of its peak; `bias` = area-weighted (T - MC) / MC "
        "over those bins (front: theta < 90 deg, back: theta > 90 deg); `worst` = the largest |T/MC - 1| and its bin.\n\n";
  md += "| technique |";
  for (const auto m : kMaterials) md += " " + std::string(m) + " mean | bias | front | back | worst (deg) |";
  md += "\n|---|";
  for (std::size_t m = 0; m < kMaterials.size(); ++m) md += "---:|---:|---:|---:|---:|";
  md += "\n";
  for (std::size_t ci = 0; ci < configs.size(); ++ci) {
    md += "| " + configs[ci].technique.label + " |";
    for (const json& r : rows[ci])
      md += cfmt(" %.1f%% | %+.1f%% | %+.1f%% | %+.1f%% | %.0f%% (%.0f) |", 100 * mean3(r, "sphere_mean_abs_rel"),
                 100 * mean3(r, "sphere_bias"), 100 * mean3(r, "sphere_bias_front"), 100 * mean3(r, "sphere_bias_back"),
                 100 * mean3(r, "sphere_worst"), r.at("G").at("sphere_worst_theta_deg").get<double>());
    md += "\n";
  }
  md += "\n## Slab (60 mm thick, 200 mm wide, normal incidence): pi L / T(0) over the central disc against the "
        "Monte Carlo's per-entering-flux pi L (45 deg cone)\n\n| technique |";
  for (const auto m : kMaterials) md += " " + std::string(m) + " R G B | rel. error (mean) |";
  md += "\n|---|";
  for (std::size_t m = 0; m < kMaterials.size(); ++m) md += "---:|---:|";
  md += "\n| Monte Carlo (total) |";
  for (const auto m : kMaterials) {
    const json& mcm = mc.at("materials").at(std::string(m));
    md += cfmt(" %.3f %.3f %.3f | |", mc_slab(mcm.at("R"), Against::total), mc_slab(mcm.at("G"), Against::total),
               mc_slab(mcm.at("B"), Against::total));
  }
  md += "\n";
  for (std::size_t ci = 0; ci < configs.size(); ++ci) {
    md += "| " + configs[ci].technique.label + " |";
    for (const json& r : rows[ci])
      md += cfmt(" %.3f %.3f %.3f | %+.1f%% |", r.at("R").at("slab_pi_radiance_over_T0").get<double>(),
                 r.at("G").at("slab_pi_radiance_over_T0").get<double>(), r.at("B").at("slab_pi_radiance_over_T0").get<double>(),
                 100 * mean3(r, "slab_rel_error"));
    md += "\n";
  }
  // Per-bin detail, green channel: the SSLPV grids whose steps cover the same distance (steps = cells / 2,
  // half the volume's width), and the BRDF-SSS terms.
  std::vector<std::size_t> shown;
  for (std::size_t ci = 0; ci < configs.size(); ++ci)
    if (configs[ci].technique.kind == Technique::Kind::sslpv && 2 * configs[ci].technique.steps == configs[ci].technique.resolution)
      shown.push_back(ci);
  for (std::size_t ci = 0; ci < configs.size(); ++ci)
    if (configs[ci].technique.kind == Technique::Kind::brdf_sss) shown.push_back(ci);
  for (std::size_t m = 0; m < kMaterials.size(); ++m) {
    const json& mcg = mc.at("materials").at(std::string(kMaterials[m])).at("G");
    md += "\n## " + std::string(kMaterials[m]) + " sphere, green, per bin (pi L; MC M = exitance, all directions)\n\n";
    md += "| theta | MC M | MC piL45 | MC single |";
    for (const std::size_t ci : shown) md += " " + configs[ci].technique.label + " |";
    md += "\n|---:|---:|---:|---:|";
    for (std::size_t k = 0; k < shown.size(); ++k) md += "---:|";
    md += "\n";
    const auto mm = mcg.at("sphere").at("exitance").get<std::vector<double>>();
    const auto cone = mc_sphere(mcg, Against::total), single = mc_sphere(mcg, Against::single);
    for (unsigned b = 0; b < kThetaBins; ++b) {
      md += cfmt("| %.0f | %.4g | %.4g | %.4g |", theta_deg[b], mm[b], cone[b], single[b]);
      for (const std::size_t ci : shown)
        md += cfmt(" %.4g |", rows[ci][m].at("G").at("sphere_pi_radiance")[b].get<double>());
      md += "\n";
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const std::filesystem::path dir(out_dir);
  std::ofstream(dir / (stem + ".json")) << doc.dump(1) << "\n";
  std::ofstream(dir / (stem + ".md")) << md;
  std::printf("wrote %s and %s\n", (dir / (stem + ".json")).c_str(), (dir / (stem + ".md")).c_str());
  return 0;
}

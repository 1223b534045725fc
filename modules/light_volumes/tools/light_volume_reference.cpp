// The light-volume subcommand of brume-reference: in-scatter over given lit intervals, printed as {"cases": [{"La": ...}, ...]}.
//
//   brume-reference light-volume CASES.json [--path cpu|tables|null|gl]
// cases: objects with s (light position, the viewer at the origin), v (view direction, normalised
// here), kt, I0, g and lit (a list of [a, b], b a number or "inf") — the format of
// tests/data/reference/lit_intervals.json. --path cpu: point_inscatter in double (Sun et al.'s F
// for g = 0, brume_airlight's exact-HG quadrature otherwise). The other paths evaluate F(x), the
// airlight from the eye to distance x, where a light volume's fragment shader does — through the
// airlight module's exact-HG H table in float (tables: its CPU path; gl: airlight_eval.comp on a
// headless GL 4.5 context; null: that shader's CPU twin on the null device) — and sum
// F(b) − F(a) in double: the accuracy a frame's +F / −F blending can reach. Bad input exits 2 with
// a message naming the file, case and field; nothing is printed on stdout then.
#include "light_volume_reference.hpp"

#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "airlight_eval.hpp"
#include "brume/airlight/airlight_tables.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/lit_inscatter.hpp"
#include "brume/reference/reference_device.hpp"

namespace brume::light_volumes {
namespace {

constexpr const char* kUsage = "usage: light-volume CASES.json [--path cpu|tables|null|gl]\n";

struct Options {
  std::string file;
  std::string path = "cpu";
};

Result<Options> parse_args(std::span<const std::string_view> args) {
  if (args.empty() || args[0].starts_with("--"))
    return make_error(LightVolumesErrc::tool_usage, "{}", "no CASES.json given");
  Options o;
  o.file = std::string(args[0]);
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string a(args[i]);
    if (i + 1 >= args.size()) return make_error(LightVolumesErrc::tool_usage, "option {} needs a value", a);
    const std::string v(args[++i]);
    if (a == "--path") {
      if (v != "cpu" && v != "tables" && v != "null" && v != "gl")
        return make_error(LightVolumesErrc::tool_usage, "--path: '{}' is not cpu, tables, null or gl", v);
      o.path = v;
    } else {
      return make_error(LightVolumesErrc::tool_usage, "unknown option {}", a);
    }
  }
  return o;
}

struct Case {
  PointLightRay ray;
  double g = 0.0;
  std::vector<LitInterval> lit;
};

Result<double> number(const nlohmann::json& v, const std::string& where, bool allow_inf) {
  if (allow_inf && v.is_string() && v.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
  if (!v.is_number()) return make_error(LightVolumesErrc::tool_input, "{} = {} is not a number", where, v.dump());
  return v.get<double>();
}

Result<glm::dvec3> vec3_field(const nlohmann::json& c, const char* name, const std::string& where) {
  if (!c.contains(name)) return make_error(LightVolumesErrc::tool_input, "{}: field {} is missing", where, name);
  const auto& v = c.at(name);
  if (!v.is_array() || v.size() != 3)
    return make_error(LightVolumesErrc::tool_input, "{}: field {} = {} is not a list of 3 numbers", where, name, v.dump());
  glm::dvec3 out{};
  for (int i = 0; i < 3; ++i) {
    auto x = number(v.at(static_cast<std::size_t>(i)), fmt::format("{}: {}[{}]", where, name, i), false);
    BRUME_TRY(x);
    if (!std::isfinite(*x)) return make_error(LightVolumesErrc::tool_input, "{}: {}[{}] = {} is not finite", where, name, i, *x);
    out[i] = *x;
  }
  return out;
}

Result<double> number_field(const nlohmann::json& c, const char* name, const std::string& where) {
  if (!c.contains(name)) return make_error(LightVolumesErrc::tool_input, "{}: field {} is missing", where, name);
  return number(c.at(name), fmt::format("{}: field {}", where, name), false);
}

Result<Case> load_case(const nlohmann::json& c, const std::string& where) {
  if (!c.is_object()) return make_error(LightVolumesErrc::tool_input, "{}: not an object", where);
  Case k;
  auto s = vec3_field(c, "s", where);
  auto v = vec3_field(c, "v", where);
  auto kt = number_field(c, "kt", where);
  auto i0 = number_field(c, "I0", where);
  auto g = number_field(c, "g", where);
  BRUME_TRY(s);
  BRUME_TRY(v);
  BRUME_TRY(kt);
  BRUME_TRY(i0);
  BRUME_TRY(g);
  const double len = glm::length(*v);
  if (!(len > 0.0)) return make_error(LightVolumesErrc::tool_input, "{}: field v is the zero vector", where);
  k.ray = PointLightRay{glm::dvec3(0.0), *v / len, *s, *kt, *i0};
  k.g = *g;
  BRUME_TRY(validate_point_light_ray(k.ray, exact_hg(k.g), where));
  if (!c.contains("lit") || !c.at("lit").is_array())
    return make_error(LightVolumesErrc::tool_input, "{}: field lit is missing or not a list", where);
  std::size_t i = 0;
  for (const auto& l : c.at("lit")) {
    const std::string w = fmt::format("{}: lit[{}]", where, i++);
    if (!l.is_array() || l.size() != 2)
      return make_error(LightVolumesErrc::tool_input, "{} = {} is not [a, b]", w, l.dump());
    auto a = number(l.at(0), w + "[0]", false);
    auto b = number(l.at(1), w + "[1]", true);
    BRUME_TRY(a);
    BRUME_TRY(b);
    k.lit.push_back({*a, *b});
  }
  BRUME_TRY(validate_lit_intervals(k.lit, where));
  return k;
}

Result<std::vector<Case>> load_cases(const Options& o) {
  std::ifstream in(o.file);
  if (!in) return make_error(LightVolumesErrc::tool_input, "{}: cannot open", o.file);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    return make_error(LightVolumesErrc::tool_input, "{}: not valid JSON: {}", o.file, e.what());
  }
  if (!j.is_object() || !j.contains("cases") || !j.at("cases").is_array())
    return make_error(LightVolumesErrc::tool_input, "{}: no \"cases\" array", o.file);
  std::vector<Case> out;
  std::size_t i = 0;
  for (const auto& c : j.at("cases")) {
    auto k = load_case(c, fmt::format("{}: cases[{}]", o.file, i++));
    BRUME_TRY(k);
    out.push_back(std::move(*k));
  }
  return out;
}

// The airlight ray from the eye to distance x (x = +inf: nothing hit).
airlight::AirlightRay airlight_ray_to(const PointLightRay& r, double x) {
  const glm::dvec3 s = r.light - r.eye;
  airlight::AirlightRay a;
  a.dsv = glm::length(s);
  a.gamma = std::atan2(glm::length(glm::cross(r.dir, s)), glm::dot(r.dir, s));
  a.kt = r.kt;
  a.length = x;
  a.intensity = r.intensity;
  return a;
}

Result<std::vector<double>> evaluate(const Options& o, const std::vector<Case>& cases) {
  std::vector<double> la(cases.size(), 0.0);
  if (o.path == "cpu") {
    for (std::size_t i = 0; i < cases.size(); ++i) la[i] = point_inscatter(cases[i].ray, exact_hg(cases[i].g), cases[i].lit);
    return la;
  }
  airlight::AirlightTablesDesc desc;
  desc.j_size_a = desc.j_size_b = 2;  // F only: the J tables are not read
  desc.j_layers = 1;
  desc.legendre = false;
  desc.exact = true;
  jobs::JobSystem jobs({.worker_threads = 1});
  std::unique_ptr<reference::ReferenceDevice> device;
  if (o.path != "tables") {
    auto d = reference::open_reference_device(o.path, &jobs);
    BRUME_TRY(d);
    device = std::move(*d);
  }
  std::map<double, std::vector<std::size_t>> by_g;
  for (std::size_t i = 0; i < cases.size(); ++i) by_g[cases[i].g].push_back(i);
  for (const auto& [g, idx] : by_g) {
    desc.exact_g = g;
    const airlight::AirlightTables t = airlight::build_airlight_tables(desc, jobs::ParallelFor(jobs));
    // One ray per interval end: F at b with a + sign, F at a with a − sign (F(0) = 0 is not evaluated).
    std::vector<airlight::AirlightRay> rays;
    std::vector<std::pair<std::size_t, double>> sign_of;
    for (std::size_t i : idx)
      for (const LitInterval& l : cases[i].lit) {
        if (!(l.b > l.a)) continue;
        rays.push_back(airlight_ray_to(cases[i].ray, l.b));
        sign_of.emplace_back(i, 1.0);
        if (l.a > 0.0) {
          rays.push_back(airlight_ray_to(cases[i].ray, l.a));
          sign_of.emplace_back(i, -1.0);
        }
      }
    std::vector<double> f(rays.size(), 0.0);
    if (o.path == "tables") {
      for (std::size_t k = 0; k < rays.size(); ++k) f[k] = airlight::airlight_tabulated(rays[k], exact_hg(g), t.h_exact);
    } else {
      auto eval = airlight::AirlightEvaluator::create(device->device(), t);
      BRUME_TRY(eval);
      auto out = eval->airlight(rays, exact_hg(g));
      BRUME_TRY(out);
      for (std::size_t k = 0; k < rays.size(); ++k) f[k] = (*out)[k];
    }
    for (std::size_t k = 0; k < rays.size(); ++k) la[sign_of[k].first] += sign_of[k].second * f[k];
  }
  return la;
}

}  // namespace

int run_light_volume_reference(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    out << kUsage;
    return 0;
  }
  auto opt = parse_args(args);
  if (!opt.ok()) {
    err << "brume-reference light-volume: " << opt.error().message << "\n" << kUsage;
    return 2;
  }
  auto cases = load_cases(*opt);
  if (!cases.ok()) {
    err << "brume-reference light-volume: " << cases.error().message << "\n";
    return 2;
  }
  auto values = evaluate(*opt, *cases);
  if (!values.ok()) {
    err << "brume-reference light-volume: " << values.error().message << "\n";
    return 1;
  }
  nlohmann::json j;
  j["cases"] = nlohmann::json::array();
  for (std::size_t i = 0; i < cases->size(); ++i) {
    const double la = (*values)[i];
    if (!std::isfinite(la)) {
      err << "brume-reference light-volume: " << opt->file << ": cases[" << i << "]: La = " << la
          << " (the light lies on a lit interval, or the quadrature did not converge)\n";
      return 1;
    }
    j["cases"].push_back({{"La", la}});
  }
  out << j.dump(2) << "\n";
  return 0;
}

}  // namespace brume::light_volumes

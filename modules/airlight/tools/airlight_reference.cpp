// The airlight subcommand of brume-reference: evaluates the model on a JSON file of cases and prints {"cases": [{"La": ...}, ...]}.
//
//   brume-reference airlight CASES.json [--phase exact|legendre] [--order N] [--path cpu|tables|gl|null]
// cases: objects with dsv, gamma, kt, D (number or "inf"), g, I0 (the format of
// tests/data/reference/airlight_point_light.json). --path cpu: the double CPU reference
// (airlight_exact); tables: the float table path on the CPU; gl: airlight_eval.comp on a headless
// GL 4.5 context (llvmpipe in CI); null: the same RHI code on the null device, which runs the
// shader's CPU twin. Bad input exits 2 with a message naming the file, case and field.
#include "airlight_reference.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "brume/airlight/airlight_exact.hpp"
#include "brume/airlight/airlight_params.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/airlight/airlight_tables.hpp"
#include "brume/base/error.hpp"

#include "airlight_eval.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/reference/reference_device.hpp"

namespace brume::airlight {
namespace {

constexpr const char* kUsage =
    "usage: airlight CASES.json [--phase exact|legendre] [--order N] [--path cpu|tables|gl|null]\n";

struct Options {
  std::string file;
  PhaseMode mode = PhaseMode::kExact;
  int order = kDefaultLegendreOrder;
  std::string path = "cpu";
};

Result<Options> parse_args(std::span<const std::string_view> args) {
  if (args.empty() || args[0].starts_with("--"))
    return make_error(AirlightErrc::tool_usage, "{}", "no CASES.json given");
  Options o;
  o.file = std::string(args[0]);
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string a(args[i]);
    if (i + 1 >= args.size()) return make_error(AirlightErrc::tool_usage, "option {} needs a value", a);
    const std::string v(args[++i]);
    if (a == "--phase") {
      if (v == "exact") o.mode = PhaseMode::kExact;
      else if (v == "legendre") o.mode = PhaseMode::kLegendre;
      else return make_error(AirlightErrc::tool_usage, "--phase: '{}' is not exact or legendre", v);
    } else if (a == "--order") {
      try {
        o.order = std::stoi(v);
      } catch (const std::exception&) {
        return make_error(AirlightErrc::tool_usage, "--order: '{}' is not an integer", v);
      }
    } else if (a == "--path") {
      if (v != "cpu" && v != "tables" && v != "gl" && v != "null")
        return make_error(AirlightErrc::tool_usage, "--path: '{}' is not cpu, tables, gl or null", v);
      o.path = v;
    } else {
      return make_error(AirlightErrc::tool_usage, "unknown option {}", a);
    }
  }
  return o;
}

struct Case {
  AirlightRay ray;
  double g = 0.0;
};

Result<double> number_field(const nlohmann::json& c, const char* name, const std::string& where, bool allow_inf) {
  if (!c.contains(name)) return make_error(AirlightErrc::tool_input, "{}: field {} is missing", where, name);
  const auto& v = c.at(name);
  if (allow_inf && v.is_string() && v.get<std::string>() == "inf") return std::numeric_limits<double>::infinity();
  if (!v.is_number()) return make_error(AirlightErrc::tool_input, "{}: field {} = {} is not a number", where, name, v.dump());
  return v.get<double>();
}

Result<std::vector<Case>> load_cases(const Options& o) {
  std::ifstream in(o.file);
  if (!in) return make_error(AirlightErrc::tool_input, "{}: cannot open", o.file);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    return make_error(AirlightErrc::tool_input, "{}: not valid JSON: {}", o.file, e.what());
  }
  if (!j.contains("cases") || !j.at("cases").is_array()) return make_error(AirlightErrc::tool_input, "{}: no \"cases\" array", o.file);
  std::vector<Case> out;
  std::size_t i = 0;
  for (const auto& c : j.at("cases")) {
    const std::string where = fmt::format("{}: cases[{}]", o.file, i++);
    Case k;
    auto dsv = number_field(c, "dsv", where, false);
    auto gamma = number_field(c, "gamma", where, false);
    auto kt = number_field(c, "kt", where, false);
    auto d = number_field(c, "D", where, true);
    auto g = number_field(c, "g", where, false);
    auto i0 = number_field(c, "I0", where, false);
    for (const auto* r : {&dsv, &gamma, &kt, &d, &g, &i0})
      if (!r->ok()) return r->error();
    if (!(*dsv >= 0.0) || !std::isfinite(*dsv)) return make_error(AirlightErrc::tool_input, "{}: dsv = {} must be finite and >= 0", where, *dsv);
    // A gamma computed as acos of a rounded cosine may land an ulp or two outside [0, pi]: clamp
    // those as airlight_exact does; anything further out is a wrong input.
    constexpr double kPi = 3.14159265358979324;
    constexpr double kGammaSlack = 1e-12;
    if (!(*gamma >= -kGammaSlack && *gamma <= kPi + kGammaSlack))
      return make_error(AirlightErrc::tool_input, "{}: gamma = {} must lie in [0, pi]", where, *gamma);
    *gamma = std::clamp(*gamma, 0.0, kPi);
    if (!(*d >= 0.0)) return make_error(AirlightErrc::tool_input, "{}: D = {} must be >= 0 or \"inf\"", where, *d);
    BRUME_TRY(validate_medium_params({*kt, *kt, *kt}, *g, 1.0, where));
    BRUME_TRY(validate_point_light({*i0, *i0, *i0}, where));
    k.ray = AirlightRay{*dsv, *gamma, *kt, *d, *i0};
    k.g = *g;
    out.push_back(k);
  }
  return out;
}

// Cases grouped by g: exact-mode tables and GL uniforms are per g.
std::map<double, std::vector<std::size_t>> by_g(const std::vector<Case>& cases) {
  std::map<double, std::vector<std::size_t>> m;
  for (std::size_t i = 0; i < cases.size(); ++i) m[cases[i].g].push_back(i);
  return m;
}

Result<std::vector<double>> evaluate(const Options& o, const std::vector<Case>& cases) {
  std::vector<double> la(cases.size(), 0.0);
  if (o.path == "cpu") {
    for (std::size_t i = 0; i < cases.size(); ++i)
      la[i] = airlight_exact(cases[i].ray, AirlightPhase{o.mode, cases[i].g, o.order});
    return la;
  }
  AirlightTablesDesc desc;
  desc.j_size_a = desc.j_size_b = 2;  // La only: the J tables are not read
  desc.j_layers = 1;
  jobs::JobSystem jobs({.worker_threads = 1});
  std::unique_ptr<reference::ReferenceDevice> device;
  if (o.path == "gl" || o.path == "null") {
    auto d = reference::open_reference_device(o.path, &jobs);
    BRUME_TRY(d);
    device = std::move(*d);
  }
  for (const auto& [g, idx] : by_g(cases)) {
    desc.legendre = o.mode == PhaseMode::kLegendre;
    desc.exact = o.mode == PhaseMode::kExact;
    desc.exact_g = g;
    const AirlightTables t = build_airlight_tables(desc, jobs::ParallelFor(jobs));
    const AirlightPhase ph{o.mode, g, o.order};
    if (o.path == "tables") {
      const HTable& h = desc.exact ? t.h_exact : t.h_legendre;
      for (std::size_t i : idx) la[i] = airlight_tabulated(cases[i].ray, ph, h);
      continue;
    }
    auto eval = AirlightEvaluator::create(device->device(), t);
    BRUME_TRY(eval);
    std::vector<AirlightRay> rays;
    for (std::size_t i : idx) rays.push_back(cases[i].ray);
    auto out = eval->airlight(rays, ph);
    BRUME_TRY(out);
    for (std::size_t k = 0; k < idx.size(); ++k) la[idx[k]] = (*out)[k];
  }
  return la;
}

}  // namespace

int run_airlight_reference(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    out << kUsage;
    return 0;
  }
  auto opt = parse_args(args);
  if (!opt.ok()) {
    err << "brume-reference airlight: " << opt.error().message << "\n" << kUsage;
    return 2;
  }
  if (auto st = validate_phase(AirlightPhase{opt->mode, 0.0, opt->order}, "--order"); !st.ok()) {
    err << "brume-reference airlight: " << st.error().message << "\n";
    return 2;
  }
  auto cases = load_cases(*opt);
  if (!cases.ok()) {
    err << "brume-reference airlight: " << cases.error().message << "\n";
    return 2;
  }
  auto la = evaluate(*opt, *cases);
  if (!la.ok()) {
    err << "brume-reference airlight: " << la.error().message << "\n";
    return 1;
  }
  nlohmann::json j;
  j["cases"] = nlohmann::json::array();
  for (double v : *la) j["cases"].push_back({{"La", v}});
  out << j.dump(1) << "\n";
  return 0;
}

}  // namespace brume::airlight

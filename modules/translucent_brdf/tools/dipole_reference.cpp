// The dipole subcommand of brume-reference: Jensen's Rd(r) and its closed-form total per material.
//
//   brume-reference dipole MATERIALS.json
// input  {"materials": [{"sigma_s_prime": s, "sigma_a": a, "eta": n, "r": [r0, r1, ...]}, ...]}
// output {"materials": [{"Rd": [Rd(r0), ...], "Rd_total": x}, ...]}
// in any consistent length unit (Rd in 1/length^2). Bad input exits 2 with a message naming the
// file, material and field, and prints nothing on stdout.
#include "dipole_reference.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "brume/translucent_brdf/dipole.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"

namespace brume::translucent_brdf {
namespace {

constexpr const char* kUsage = "usage: dipole MATERIALS.json\n";

struct Entry {
  DipoleMaterial m;
  std::vector<double> r;
};

Result<double> number_field(const nlohmann::json& c, const char* name, const std::string& where) {
  if (!c.contains(name)) return make_error(TranslucentBrdfErrc::tool_input, "{}: field {} is missing", where, name);
  const auto& v = c.at(name);
  if (!v.is_number()) return make_error(TranslucentBrdfErrc::tool_input, "{}: field {} = {} is not a number", where, name, v.dump());
  return v.get<double>();
}

Result<Entry> load_entry(const nlohmann::json& c, const std::string& where) {
  if (!c.is_object()) return make_error(TranslucentBrdfErrc::tool_input, "{}: not an object", where);
  auto s = number_field(c, "sigma_s_prime", where);
  BRUME_TRY(s);
  auto a = number_field(c, "sigma_a", where);
  BRUME_TRY(a);
  auto eta = number_field(c, "eta", where);
  BRUME_TRY(eta);
  Entry e{{*s, *a, *eta}, {}};
  const Status valid = validate(e.m);
  if (!valid.ok()) return valid.error().with_context(where);
  if (!c.contains("r") || !c.at("r").is_array())
    return make_error(TranslucentBrdfErrc::tool_input, "{}: field r is missing or not a list", where);
  std::size_t i = 0;
  for (const auto& r : c.at("r")) {
    if (!r.is_number() || !(r.get<double>() >= 0.0))
      return make_error(TranslucentBrdfErrc::bad_radius, "{}: r[{}] = {} is not a number >= 0", where, i, r.dump());
    e.r.push_back(r.get<double>());
    ++i;
  }
  return e;
}

Result<std::vector<Entry>> load(const std::string& file) {
  std::ifstream in(file);
  if (!in) return make_error(TranslucentBrdfErrc::tool_input, "{}: cannot open", file);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& ex) {
    return make_error(TranslucentBrdfErrc::tool_input, "{}: not valid JSON: {}", file, ex.what());
  }
  if (!j.is_object() || !j.contains("materials") || !j.at("materials").is_array())
    return make_error(TranslucentBrdfErrc::tool_input, "{}: no \"materials\" array", file);
  std::vector<Entry> out;
  std::size_t i = 0;
  for (const auto& c : j.at("materials")) {
    auto e = load_entry(c, fmt::format("{}: materials[{}]", file, i++));
    BRUME_TRY(e);
    out.push_back(std::move(*e));
  }
  return out;
}

}  // namespace

int run_dipole_reference(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
    out << kUsage;
    return 0;
  }
  if (args.size() != 1 || args[0].starts_with("--")) {
    err << "brume-reference dipole: expects exactly one MATERIALS.json\n" << kUsage;
    return 2;
  }
  const auto entries = load(std::string(args[0]));
  if (!entries.ok()) {
    err << "brume-reference dipole: " << entries.error().message << "\n";
    return 2;
  }
  nlohmann::json materials = nlohmann::json::array();
  for (const Entry& e : *entries) {
    const DipoleCoefficients c = dipole_coefficients(e.m);
    nlohmann::json rd = nlohmann::json::array();
    for (double r : e.r) rd.push_back(dipole_rd(c, r));
    materials.push_back({{"Rd", rd}, {"Rd_total", dipole_rd_total(c)}});
  }
  out << nlohmann::json{{"materials", materials}}.dump(1) << "\n";
  return 0;
}

}  // namespace brume::translucent_brdf

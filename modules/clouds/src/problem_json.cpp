// PROBLEM.json parsing with errors that name the field.
#include "brume/clouds/problem_json.hpp"

#include "brume/clouds/clouds_error.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace brume::clouds {
namespace {

using nlohmann::json;

Result<double> number(const json& j, const std::string& field) {
  if (!j.is_number()) return make_error(code(CloudsErrc::invalid_problem), "{}: expected a number, got {}", field, j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) return make_error(code(CloudsErrc::invalid_problem), "{}: {} is not finite", field, v);
  return v;
}

Result<std::array<std::uint32_t, 3>> index3(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) return make_error(code(CloudsErrc::invalid_problem), "{}: expected [i, j, k], got {}", field, j.dump());
  std::array<std::uint32_t, 3> out{};
  for (std::size_t a = 0; a < 3; ++a) {
    const json& e = j[a];
    if (!e.is_number_integer() || e.get<std::int64_t>() < 0 || e.get<std::int64_t>() > 0x7fffffff)
      return make_error(code(CloudsErrc::invalid_problem), "{}[{}]: expected an integer >= 0, got {}", field, a, e.dump());
    out[a] = static_cast<std::uint32_t>(e.get<std::int64_t>());
  }
  return out;
}

Status only_fields(const json& j, const std::string& where, std::initializer_list<const char*> allowed) {
  const std::set<std::string> ok(allowed.begin(), allowed.end());
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!ok.count(it.key())) return make_error(code(CloudsErrc::invalid_problem), "{}{}: unknown field", where, it.key());
  return {};
}

Result<FaceCondition> face(const json& b, const char* name) {
  const std::string field = std::string("boundary.") + name;
  if (!b.contains(name)) return make_error(code(CloudsErrc::invalid_problem), "{}: missing (every face needs a condition)", field);
  const json& f = b[name];
  if (!f.is_object() || !f.contains("type") || !f["type"].is_string())
    return make_error(code(CloudsErrc::invalid_problem), "{}: expected {{\"type\": \"dirichlet\" | \"neumann\" | \"robin\", ...}}, got {}", field, f.dump());
  const std::string type = f["type"].get<std::string>();
  FaceCondition c;
  if (type == "dirichlet") {
    if (auto s = only_fields(f, field + ".", {"type", "value"}); !s) return s.error();
    if (!f.contains("value")) return make_error(code(CloudsErrc::invalid_problem), "{}.value: missing", field);
    auto v = number(f["value"], field + ".value");
    if (!v) return v.error();
    c.type = FaceCondition::Type::dirichlet;
    c.value = *v;
  } else if (type == "neumann") {
    if (auto s = only_fields(f, field + ".", {"type"}); !s) return s.error();
    c.type = FaceCondition::Type::neumann;
  } else if (type == "robin") {
    if (auto s = only_fields(f, field + ".", {"type", "A"}); !s) return s.error();
    if (!f.contains("A")) return make_error(code(CloudsErrc::invalid_problem), "{}.A: missing", field);
    auto v = number(f["A"], field + ".A");
    if (!v) return v.error();
    c.type = FaceCondition::Type::robin;
    c.A = *v;
  } else {
    return make_error(code(CloudsErrc::invalid_problem), "{}.type: \"{}\" (expected dirichlet, neumann or robin)", field, type);
  }
  return c;
}

}  // namespace

Result<DiffusionProblem> parse_diffusion_problem(const json& j) {
  if (!j.is_object()) return make_error(code(CloudsErrc::invalid_problem), "the problem must be a JSON object");
  if (auto s = only_fields(j, "", {"size", "h", "D", "sigma_a", "sources", "boundary", "probes", "tolerance", "solver",
                                   "cycle", "max_cycles"});
      !s)
    return s.error();
  for (const char* required : {"size", "h", "D", "sigma_a", "boundary"})
    if (!j.contains(required)) return make_error(code(CloudsErrc::invalid_problem), "{}: missing", required);
  DiffusionProblem p;
  {
    auto size = index3(j["size"], "size");
    if (!size) return size.error();
    p.box.cells = *size;
  }
  {
    auto h = number(j["h"], "h");
    if (!h) return h.error();
    p.box.h = *h;
    auto D = number(j["D"], "D");
    if (!D) return D.error();
    p.box.diffusion = {*D};
    auto sa = number(j["sigma_a"], "sigma_a");
    if (!sa) return sa.error();
    p.box.absorption = {*sa};
  }
  const json& b = j["boundary"];
  if (!b.is_object()) return make_error(code(CloudsErrc::invalid_problem), "boundary: expected an object with the faces x-, x+, y-, y+, z-, z+");
  if (auto s = only_fields(b, "boundary.", {"x-", "x+", "y-", "y+", "z-", "z+"}); !s) return s.error();
  for (std::size_t f = 0; f < 6; ++f) {
    auto c = face(b, kFaceNames[f]);
    if (!c) return c.error();
    p.box.faces[f] = *c;
  }
  if (j.contains("sources")) {
    const json& s = j["sources"];
    if (!s.is_array()) return make_error(code(CloudsErrc::invalid_problem), "sources: expected a list of {{\"index\": [i, j, k], \"Q\": q}}");
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string field = "sources[" + std::to_string(i) + "]";
      if (!s[i].is_object() || !s[i].contains("index") || !s[i].contains("Q"))
        return make_error(code(CloudsErrc::invalid_problem), "{}: expected {{\"index\": [i, j, k], \"Q\": q}}, got {}", field, s[i].dump());
      if (auto st = only_fields(s[i], field + ".", {"index", "Q"}); !st) return st.error();
      auto idx = index3(s[i]["index"], field + ".index");
      if (!idx) return idx.error();
      auto q = number(s[i]["Q"], field + ".Q");
      if (!q) return q.error();
      p.box.sources.push_back({*idx, *q});
    }
  }
  if (auto s = validate(p.box); !s) return s.error();
  const auto nodes = p.box.nodes();
  if (j.contains("probes")) {
    const json& pr = j["probes"];
    if (!pr.is_array()) return make_error(code(CloudsErrc::invalid_problem), "probes: expected a list of {{\"index\": [i, j, k]}} or {{\"m\": [x, y, z]}}");
    for (std::size_t i = 0; i < pr.size(); ++i) {
      const std::string field = "probes[" + std::to_string(i) + "]";
      const json& e = pr[i];
      Probe probe;
      if (e.is_object() && e.size() == 1 && e.contains("index")) {
        auto idx = index3(e["index"], field + ".index");
        if (!idx) return idx.error();
        for (std::size_t a = 0; a < 3; ++a)
          if ((*idx)[a] >= nodes[a])
            return make_error(code(CloudsErrc::invalid_problem), "{}.index: {} along {} is outside the nodes 0..{}", field, (*idx)[a], "xyz"[a], nodes[a] - 1);
        probe.node = *idx;
      } else if (e.is_object() && e.size() == 1 && e.contains("m")) {
        const json& m = e["m"];
        if (!m.is_array() || m.size() != 3) return make_error(code(CloudsErrc::invalid_problem), "{}.m: expected [x, y, z], got {}", field, m.dump());
        probe.at_node = false;
        for (std::size_t a = 0; a < 3; ++a) {
          auto v = number(m[a], field + ".m[" + std::to_string(a) + "]");
          if (!v) return v.error();
          const double extent = p.box.h * p.box.cells[a];
          if (*v < 0.0 || *v > extent)
            return make_error(code(CloudsErrc::invalid_problem), "{}.m[{}]: {} is outside the domain [0, {}]", field, a, *v, extent);
          probe.m[a] = *v;
        }
      } else {
        return make_error(code(CloudsErrc::invalid_problem), "{}: expected {{\"index\": [i, j, k]}} or {{\"m\": [x, y, z]}}, got {}", field, e.dump());
      }
      p.probes.push_back(probe);
    }
  }
  p.solver.solve.tolerance = 1e-10;
  if (j.contains("tolerance")) {
    auto t = number(j["tolerance"], "tolerance");
    if (!t) return t.error();
    if (!(*t > 0.0 && *t < 1.0)) return make_error(code(CloudsErrc::invalid_problem), "tolerance: {} (must be in (0, 1))", *t);
    p.solver.solve.tolerance = *t;
  }
  if (j.contains("solver")) {
    const json& s = j["solver"];
    if (s == "multigrid") {
      p.solver.method = SolverMethod::multigrid;
    } else if (s == "gauss_seidel") {
      p.solver.method = SolverMethod::gauss_seidel;
    } else {
      return make_error(code(CloudsErrc::invalid_problem), "solver: {} (expected \"multigrid\" or \"gauss_seidel\")", s.dump());
    }
  }
  if (j.contains("cycle")) {
    const json& c = j["cycle"];
    if (c == "V") {
      p.solver.multigrid.cycle = CycleType::v;
    } else if (c == "W") {
      p.solver.multigrid.cycle = CycleType::w;
    } else if (c == "F") {
      p.solver.multigrid.cycle = CycleType::f;
    } else {
      return make_error(code(CloudsErrc::invalid_problem), "cycle: {} (expected \"V\", \"W\" or \"F\")", c.dump());
    }
  }
  p.solver.solve.max_iterations = p.solver.method == SolverMethod::multigrid ? 200u : 1000000u;
  if (j.contains("max_cycles")) {
    const json& c = j["max_cycles"];
    if (!c.is_number_integer() || c.get<std::int64_t>() < 1 || c.get<std::int64_t>() > 100000000)
      return make_error(code(CloudsErrc::invalid_problem), "max_cycles: expected an integer in [1, 1e8], got {}", c.dump());
    p.solver.solve.max_iterations = static_cast<std::uint32_t>(c.get<std::int64_t>());
  }
  return p;
}

}  // namespace brume::clouds

// PROBLEM.json parsing: a valid problem round-trips into the BoxProblem, every bad field is named.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "brume/clouds/diffusion_reference.hpp"
#include "brume/clouds/problem_json.hpp"

using namespace brume::clouds;
using nlohmann::json;

namespace {

json good_problem() {
  return json::parse(R"({
    "size": [8, 1, 1], "h": 1.25, "D": 0.3333333333333333, "sigma_a": 0.05,
    "sources": [{"index": [3, 0, 0], "Q": 0.5}],
    "boundary": {"x-": {"type": "dirichlet", "value": 1}, "x+": {"type": "robin", "A": 2},
                 "y-": {"type": "neumann"}, "y+": {"type": "neumann"},
                 "z-": {"type": "neumann"}, "z+": {"type": "neumann"}},
    "probes": [{"index": [2, 0, 0]}, {"m": [2.5, 0.3, 0.0]}],
    "tolerance": 1e-11
  })");
}

std::string error_of(const json& j) {
  auto r = parse_diffusion_problem(j);
  REQUIRE_FALSE(r.ok());
  return r.error().message;
}

}  // namespace

TEST_CASE("A valid PROBLEM.json fills every field", "[null]") {
  auto r = parse_diffusion_problem(good_problem());
  REQUIRE(r.ok());
  CHECK(r->box.cells == std::array<std::uint32_t, 3>{8, 1, 1});
  CHECK(r->box.h == 1.25);
  CHECK(r->box.faces[0].type == FaceCondition::Type::dirichlet);
  CHECK(r->box.faces[0].value == 1.0);
  CHECK(r->box.faces[1].type == FaceCondition::Type::robin);
  CHECK(r->box.faces[1].A == 2.0);
  REQUIRE(r->box.sources.size() == 1);
  CHECK(r->box.sources[0].strength == 0.5);
  REQUIRE(r->probes.size() == 2);
  CHECK_FALSE(r->probes[1].at_node);
  CHECK(r->solver.solve.tolerance == 1e-11);
  CHECK(r->solver.method == SolverMethod::multigrid);
}

TEST_CASE("Every bad field of PROBLEM.json is named in the error", "[null]") {
  struct Case {
    const char* pointer;
    json value;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {"/size", json::array({8, 0, 1}), "size: 0 cells along y"},
      {"/size", json::array({8, 1}), "size: expected [i, j, k]"},
      {"/h", -1.0, "h: -1"},
      {"/h", "big", "h: expected a number"},
      {"/D", 0.0, "D: 0"},
      {"/sigma_a", -0.1, "sigma_a: -0.1"},
      {"/boundary/x+/A", 0.0, "boundary.x+.A: 0"},
      {"/boundary/x-/type", "periodic", "boundary.x-.type: \"periodic\""},
      {"/boundary/y-/value", 3.0, "boundary.y-.value: unknown field"},
      {"/sources/0/index", json::array({9, 0, 0}), "sources[0].index: 9 along x is outside the nodes 0..8"},
      {"/sources/0/index", json::array({0, 0, 0}), "sources[0].index: the node lies on the dirichlet face x-"},
      {"/sources/0/Q", "one", "sources[0].Q: expected a number"},
      {"/probes/1/m", json::array({11.0, 0.0, 0.0}), "probes[1].m[0]: 11 is outside the domain [0, 10]"},
      {"/probes/0/index", json::array({0, 2, 0}), "probes[0].index: 2 along y is outside the nodes 0..1"},
      {"/tolerance", 2.0, "tolerance: 2"},
      {"/solver", "cg", "solver: \"cg\""},
      {"/cycle", "X", "cycle: \"X\""},
      {"/max_cycles", 0, "max_cycles: expected an integer"},
      {"/colour", "red", "colour: unknown field"},
  };
  for (const Case& c : cases) {
    json j = good_problem();
    j[json::json_pointer(c.pointer)] = c.value;
    CAPTURE(c.pointer);
    CHECK_THAT(error_of(j), Catch::StartsWith(c.expected));
  }
  json j = good_problem();
  j["boundary"].erase("z+");
  CHECK_THAT(error_of(j), Catch::StartsWith("boundary.z+: missing"));
  j = good_problem();
  j.erase("h");
  CHECK_THAT(error_of(j), Catch::StartsWith("h: missing"));
  j = good_problem();
  j["boundary"]["x-"] = {{"type", "neumann"}};
  j["boundary"]["x+"] = {{"type", "neumann"}};
  j["sigma_a"] = 0.0;
  CHECK_THAT(error_of(j), Catch::Contains("not unique"));
}

TEST_CASE("The reference subcommand: usage errors exit 2, a bad file exits 1 naming it", "[null]") {
  std::ostringstream out, err;
  const std::vector<std::string_view> none;
  CHECK(run_diffusion_reference(none, out, err) == 2);
  CHECK_THAT(err.str(), Catch::Contains("missing PROBLEM.json"));
  err.str("");
  const std::vector<std::string_view> missing = {"/nonexistent/problem.json"};
  CHECK(run_diffusion_reference(missing, out, err) == 1);
  CHECK_THAT(err.str(), Catch::StartsWith("/nonexistent/problem.json: cannot open"));
  err.str("");
  const std::vector<std::string_view> bad_threads = {"x.json", "--threads", "many"};
  CHECK(run_diffusion_reference(bad_threads, out, err) == 2);
  CHECK(out.str().empty());
}

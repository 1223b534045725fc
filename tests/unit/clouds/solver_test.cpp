// The solvers: multigrid and red-black Gauss-Seidel reach the same solution, multigrid's
// convergence factor, V/W/F cycles, symmetry, thread-count independence, singular systems.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/multigrid.hpp"
#include "brume/clouds/red_black_gauss_seidel.hpp"
#include "brume/jobs/job_system.hpp"
#include "clouds_test_support.hpp"

using namespace brume::clouds;
using namespace brume::clouds::test;

namespace {

// Variable D and sigma_a (two decades), robin/dirichlet/neumann faces, a few sources.
BoxProblem rough_problem(std::array<std::uint32_t, 3> cells, std::uint32_t seed) {
  BoxProblem p;
  p.cells = cells;
  p.h = 0.5;
  const auto n = p.nodes();
  const std::size_t count = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  p.diffusion.resize(count);
  p.absorption.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    p.diffusion[i] = std::pow(10.0, 2.0 * u(rng) - 1.0);
    p.absorption[i] = 0.05 * u(rng);
  }
  p.faces = {robin(1.0), dirichlet(0.25), neumann(), robin(3.0), robin(0.2), neumann()};
  p.sources.push_back({{n[0] / 2, n[1] / 3, n[2] / 2}, 2.0});
  p.sources.push_back({{1, n[1] - 1, 1}, 0.5});
  return p;
}

std::vector<double> multigrid_solution(const DiffusionSystem& s, double tol, CycleType cycle, SolveReport* out = nullptr) {
  MultigridSettings ms;
  ms.cycle = cycle;
  auto mg = Multigrid::build(s, ms);
  REQUIRE(mg.ok());
  SolveSettings ss;
  ss.tolerance = tol;
  ss.max_iterations = 200;
  auto r = mg->solve(ss);
  REQUIRE(r.converged);
  if (out) *out = r;
  return r.phi;
}

}  // namespace

TEST_CASE("Multigrid and Gauss-Seidel agree to the tolerance on a variable-coefficient problem", "[null]") {
  const auto p = rough_problem({12, 9, 7}, 3);
  REQUIRE(validate(p).ok());
  const DiffusionSystem s = assemble_box_problem(p);
  const auto mg = multigrid_solution(s, 1e-12, CycleType::v);
  SolveSettings ss;
  ss.tolerance = 1e-12;
  ss.max_iterations = 200000;
  const SolveReport gs = solve_gauss_seidel(s, ss);
  REQUIRE(gs.converged);
  double scale = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < mg.size(); ++i) {
    scale = std::max(scale, std::abs(mg[i]));
    diff = std::max(diff, std::abs(mg[i] - gs.phi[i]));
  }
  // Both satisfy the same equations to 1e-12 relative residual; the condition number of this
  // small system (~1e3) bounds the difference well below 1e-8 of the solution's size.
  CHECK(diff <= 1e-8 * scale);
}

TEST_CASE("Multigrid's default V-cycle reduces the residual by at least 5x per cycle on a 64^3 box with Robin faces", "[null]") {
  // The cloud's situation: Marshak (Robin) and reflecting faces, no absorption. (With dirichlet
  // faces the vertex-centred box converges more slowly per V-cycle: modules/clouds/README.md.)
  BoxProblem p;
  p.cells = {64, 64, 64};
  p.h = 1.0 / 64;
  p.diffusion = {1.0};
  p.absorption = {0.0};
  p.faces = {robin(1.0), robin(1.0), robin(0.5), robin(2.0), neumann(), robin(1.0)};
  p.sources.push_back({{20, 30, 40}, 1.0});
  const DiffusionSystem s = assemble_box_problem(p);
  SolveReport r;
  multigrid_solution(s, 1e-10, CycleType::v, &r);
  const auto& h = r.residual_history;
  const double mean_factor = std::pow(h.back() / h.front(), 1.0 / static_cast<double>(r.iterations));
  const double last_factor = h[h.size() - 1] / h[h.size() - 2];
  std::printf("64^3 box: %u V-cycles to 1e-10, mean factor %.3f, last %.3f\n", r.iterations, mean_factor, last_factor);
  CHECK(mean_factor <= 0.2);
  CHECK(last_factor <= 0.2);
}

TEST_CASE("V, W and F cycles converge to the same solution", "[null]") {
  const auto p = rough_problem({20, 15, 10}, 7);
  const DiffusionSystem s = assemble_box_problem(p);
  SolveReport rv, rw, rf;
  const auto v = multigrid_solution(s, 1e-12, CycleType::v, &rv);
  const auto w = multigrid_solution(s, 1e-12, CycleType::w, &rw);
  const auto f = multigrid_solution(s, 1e-12, CycleType::f, &rf);
  std::printf("rough 21x16x11: cycles V %u, W %u, F %u\n", rv.iterations, rw.iterations, rf.iterations);
  for (std::size_t i = 0; i < v.size(); ++i) {
    CHECK(w[i] == Approx(v[i]).epsilon(1e-9).margin(1e-12));
    CHECK(f[i] == Approx(v[i]).epsilon(1e-9).margin(1e-12));
  }
  // W and F do at least the work of a V-cycle per cycle, so they never need more cycles.
  CHECK(rw.iterations <= rv.iterations);
  CHECK(rf.iterations <= rv.iterations);
}

TEST_CASE("A problem symmetric under x -> L - x has a symmetric solution", "[null]") {
  BoxProblem p;
  p.cells = {20, 12, 9};
  p.h = 0.25;
  p.diffusion = {0.7};
  p.absorption = {0.02};
  p.faces = {robin(1.0), robin(1.0), dirichlet(0.0), neumann(), robin(0.5), robin(2.0)};
  p.sources.push_back({{10, 6, 4}, 1.0});  // on the mirror plane
  p.sources.push_back({{3, 2, 2}, 0.5});   // and a mirrored pair
  p.sources.push_back({{17, 2, 2}, 0.5});
  const auto phi = solve(p);
  const auto n = p.nodes();
  for (std::uint32_t k = 0; k < n[2]; ++k)
    for (std::uint32_t j = 0; j < n[1]; ++j)
      for (std::uint32_t i = 0; i < n[0]; ++i) {
        const double a = phi[(k * n[1] + j) * n[0] + i], b = phi[(k * n[1] + j) * n[0] + (n[0] - 1 - i)];
        CAPTURE(i, j, k);
        CHECK(a == Approx(b).epsilon(1e-10).margin(1e-14));
      }
}

TEST_CASE("Both solvers are bit-identical for 0, 1 and 3 worker threads", "[null]") {
  // 41 x 31 x 21 nodes: above the size where sweeps run over the job system.
  const auto p = rough_problem({40, 30, 20}, 11);
  const DiffusionSystem s = assemble_box_problem(p);
  std::vector<SolveReport> mg, gs;
  for (const std::uint32_t workers : {0u, 1u, 3u}) {
    brume::jobs::JobSystem js({.worker_threads = workers});
    auto m = Multigrid::build(s);
    REQUIRE(m.ok());
    mg.push_back(m->solve({.tolerance = 1e-10, .max_iterations = 100}, &js));
    gs.push_back(solve_gauss_seidel(s, {.tolerance = 0.0, .max_iterations = 50}, &js));
  }
  for (std::size_t t = 1; t < 3; ++t) {
    CHECK(std::memcmp(mg[t].phi.data(), mg[0].phi.data(), mg[0].phi.size() * sizeof(double)) == 0);
    CHECK(mg[t].residual_history == mg[0].residual_history);
    CHECK(std::memcmp(gs[t].phi.data(), gs[0].phi.data(), gs[0].phi.size() * sizeof(double)) == 0);
  }
}

TEST_CASE("A system without absorption or a sink boundary is rejected, by validate and by multigrid", "[null]") {
  BoxProblem p;
  p.cells = {4, 4, 4};
  p.absorption = {0.0};
  p.sources.push_back({{1, 1, 1}, 1.0});
  const auto st = validate(p);
  REQUIRE_FALSE(st.ok());
  CHECK_THAT(st.error().message, Catch::Contains("not unique"));
  auto mg = Multigrid::build(assemble_box_problem(p), {.coarsest_max_unknowns = 512});
  REQUIRE_FALSE(mg.ok());
  CHECK_THAT(mg.error().message, Catch::Contains("singular"));
  CHECK(mg.error().code == code(CloudsErrc::singular_system));
}

TEST_CASE("Multigrid refuses a relaxation outside (0, 2) and no smoothing, by name", "[null]") {
  const DiffusionSystem s = assemble_box_problem(rough_problem({8, 8, 8}, 3));
  for (const double omega : {0.0, -0.5, 2.0, 2.5, std::nan("")}) {
    auto mg = Multigrid::build(s, {.relaxation = omega});
    REQUIRE_FALSE(mg.ok());
    CHECK_THAT(mg.error().message, Catch::Contains("relaxation"));
    CHECK(mg.error().code == code(CloudsErrc::invalid_settings));
  }
  auto none = Multigrid::build(s, {.pre_smooth = 0, .post_smooth = 0});
  REQUIRE_FALSE(none.ok());
  CHECK_THAT(none.error().message, Catch::Contains("no smoothing"));
  // The edges of the range that converges: omega = 1 (Gauss-Seidel) and 1.9.
  for (const double omega : {1.0, 1.9}) {
    auto mg = Multigrid::build(s, {.relaxation = omega});
    REQUIRE(mg.ok());
    CHECK(mg->solve({.tolerance = 1e-8, .max_iterations = 200}).converged);
  }
}

TEST_CASE("Gauss-Seidel stops at max_iterations and says it did not converge", "[null]") {
  const auto p = rough_problem({16, 16, 16}, 5);
  const SolveReport r = solve_gauss_seidel(assemble_box_problem(p), {.tolerance = 1e-12, .max_iterations = 7});
  CHECK_FALSE(r.converged);
  CHECK(r.iterations == 7);
  CHECK(r.residual_history.size() == 8);
  for (std::size_t i = 1; i < r.residual_history.size(); ++i) CHECK(r.residual_history[i] < r.residual_history[i - 1]);
}

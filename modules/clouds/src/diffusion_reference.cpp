// The diffusion reference subcommand: read PROBLEM.json, solve, print JSON.
#include "brume/clouds/diffusion_reference.hpp"

#include <charconv>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "brume/clouds/problem_json.hpp"
#include "brume/jobs/job_system.hpp"

namespace brume::clouds {
namespace {

constexpr const char* kUsage =
    "usage: diffusion PROBLEM.json [--threads N]\n"
    "  solves -div(D grad phi) + sigma_a phi = sources on the box of PROBLEM.json and prints\n"
    "  {\"phi\": [...], \"cycles\": n, \"residual\": r, \"residual_history\": [...], \"converged\": b}\n"
    "  --threads N  worker threads besides the caller (default 1); results do not depend on it\n";

}  // namespace

int run_diffusion_reference(std::span<const std::string_view> args, std::ostream& out, std::ostream& err) {
  std::string path;
  std::uint32_t threads = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
    if (a == "--threads") {
      if (i + 1 >= args.size()) {
        err << "diffusion: --threads needs a number\n" << kUsage;
        return 2;
      }
      const std::string_view v = args[++i];
      unsigned parsed = 0;
      const auto r = std::from_chars(v.data(), v.data() + v.size(), parsed);
      if (r.ec != std::errc{} || r.ptr != v.data() + v.size() || parsed > 256) {
        err << "diffusion: --threads " << v << ": expected an integer in [0, 256]\n";
        return 2;
      }
      threads = parsed;
    } else if (!a.empty() && a[0] == '-') {
      err << "diffusion: unknown option " << a << "\n" << kUsage;
      return 2;
    } else if (path.empty()) {
      path = std::string(a);
    } else {
      err << "diffusion: one PROBLEM.json only (got " << path << " and " << a << ")\n";
      return 2;
    }
  }
  if (path.empty()) {
    err << "diffusion: missing PROBLEM.json\n" << kUsage;
    return 2;
  }
  std::ifstream file(path);
  if (!file) {
    err << path << ": cannot open\n";
    return 1;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(file);
  } catch (const nlohmann::json::parse_error& e) {
    err << path << ": not valid JSON: " << e.what() << "\n";
    return 1;
  }
  auto problem = parse_diffusion_problem(j);
  if (!problem) {
    err << path << ": " << problem.error().message << "\n";
    return 1;
  }
  const DiffusionSystem system = assemble_box_problem(problem->box);
  std::unique_ptr<jobs::JobSystem> js;
  if (threads > 0) js = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = threads});
  auto report = solve_diffusion(system, problem->solver, js.get());
  if (!report) {
    err << path << ": " << report.error().message << "\n";
    return 1;
  }
  nlohmann::json phi = nlohmann::json::array();
  if (problem->probes.empty()) {
    for (const double v : report->phi) phi.push_back(v);
  } else {
    for (const Probe& p : problem->probes)
      phi.push_back(p.at_node ? report->phi[system.index(p.node[0], p.node[1], p.node[2])]
                              : interpolate_at(problem->box, report->phi, p.m));
  }
  nlohmann::json o;
  o["phi"] = std::move(phi);
  o["cycles"] = report->iterations;
  o["residual"] = report->residual();
  o["residual_history"] = report->residual_history;
  o["converged"] = report->converged;
  o["solver"] = problem->solver.method == SolverMethod::multigrid ? "multigrid" : "gauss_seidel";
  out << o.dump() << "\n";
  if (!report->converged) {
    err << path << ": tolerance " << problem->solver.solve.tolerance << " not reached in " << report->iterations
        << " iterations (residual " << report->residual() << ")\n";
    return 3;
  }
  return 0;
}

}  // namespace brume::clouds

// Red-black Gauss-Seidel sweeps, parallel over z-slices.
#include "brume/clouds/red_black_gauss_seidel.hpp"

#include "slice_loop.hpp"

namespace brume::clouds {
namespace {

void sweep_colour(const DiffusionSystem& s, const std::vector<double>& b, std::vector<double>& phi,
                  std::uint32_t colour, double omega, jobs::JobSystem* jobs) {
  const auto [nx, ny, nz] = s.size;
  const std::size_t sy = nx, sz = static_cast<std::size_t>(nx) * ny;
  detail::for_each_slice(jobs, nz, s.node_count(), [&](std::uint32_t k) {
    for (std::uint32_t j = 0; j < ny; ++j) {
      const std::uint32_t i0 = (colour + j + k) & 1u;
      std::size_t p = s.index(i0, j, k);
      for (std::uint32_t i = i0; i < nx; i += 2, p += 2) {
        if (!s.active[p]) continue;
        double sum = b[p];
        if (i > 0) sum += s.link[0][p - 1] * phi[p - 1];
        if (i + 1 < nx) sum += s.link[0][p] * phi[p + 1];
        if (j > 0) sum += s.link[1][p - sy] * phi[p - sy];
        if (j + 1 < ny) sum += s.link[1][p] * phi[p + sy];
        if (k > 0) sum += s.link[2][p - sz] * phi[p - sz];
        if (k + 1 < nz) sum += s.link[2][p] * phi[p + sz];
        if (omega == 1.0) {
          phi[p] = sum / s.diag[p];
        } else {
          phi[p] += omega * (sum / s.diag[p] - phi[p]);
        }
      }
    }
  });
}

}  // namespace

void red_black_sweep(const DiffusionSystem& s, const std::vector<double>& b, std::vector<double>& phi,
                     jobs::JobSystem* jobs) {
  red_black_sweep(s, b, phi, 1.0, jobs);
}

void red_black_sweep(const DiffusionSystem& s, const std::vector<double>& b, std::vector<double>& phi, double omega,
                     jobs::JobSystem* jobs) {
  sweep_colour(s, b, phi, 0, omega, jobs);
  sweep_colour(s, b, phi, 1, omega, jobs);
}

SolveReport solve_gauss_seidel(const DiffusionSystem& s, const SolveSettings& settings, jobs::JobSystem* jobs) {
  SolveReport report;
  report.phi.assign(s.node_count(), 0.0);
  double res = relative_residual(s, report.phi, jobs);
  report.work_sweeps += 1.0;
  report.residual_history.push_back(res);
  const std::uint32_t every = settings.check_every > 0 ? settings.check_every : 1;
  while (res > settings.tolerance && report.iterations < settings.max_iterations) {
    for (std::uint32_t n = 0; n < every && report.iterations < settings.max_iterations; ++n) {
      red_black_sweep(s, s.rhs, report.phi, jobs);
      ++report.iterations;
      report.work_sweeps += 1.0;
    }
    res = relative_residual(s, report.phi, jobs);
    report.work_sweeps += 1.0;
    report.residual_history.push_back(res);
  }
  report.converged = res <= settings.tolerance;
  apply_known_values(s, report.phi);
  return report;
}

}  // namespace brume::clouds

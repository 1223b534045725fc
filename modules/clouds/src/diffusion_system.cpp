// DiffusionSystem bookkeeping and the residual, shared by the smoother, multigrid and assemblies.
#include "brume/clouds/diffusion_system.hpp"

#include <cmath>

#include "slice_loop.hpp"

namespace brume::clouds {

DiffusionSystem make_empty_system(std::array<std::uint32_t, 3> size) {
  DiffusionSystem s;
  s.size = size;
  const std::size_t n = s.node_count();
  s.active.assign(n, 0);
  for (auto& l : s.link) l.assign(n, 0.0);
  s.sink.assign(n, 0.0);
  s.diag.assign(n, 0.0);
  s.rhs.assign(n, 0.0);
  s.known.assign(n, 0.0);
  return s;
}

void finalize_system(DiffusionSystem& s) {
  const auto [nx, ny, nz] = s.size;
  const std::size_t stride[3] = {1, nx, static_cast<std::size_t>(nx) * ny};
  for (std::uint32_t k = 0; k < nz; ++k)
    for (std::uint32_t j = 0; j < ny; ++j)
      for (std::uint32_t i = 0; i < nx; ++i) {
        const std::size_t p = s.index(i, j, k);
        const std::uint32_t at[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          const bool has_next = at[a] + 1 < s.size[static_cast<std::size_t>(a)];
          if (!has_next || !s.active[p] || !s.active[p + stride[a]]) s.link[static_cast<std::size_t>(a)][p] = 0.0;
        }
      }
  for (std::size_t p = 0; p < s.node_count(); ++p) s.diag[p] = s.active[p] ? s.sink[p] : 0.0;
  for (int a = 0; a < 3; ++a) {
    const auto& l = s.link[static_cast<std::size_t>(a)];
    for (std::size_t p = 0; p < s.node_count(); ++p)
      if (l[p] != 0.0) {
        s.diag[p] += l[p];
        s.diag[p + stride[a]] += l[p];
      }
  }
}

void compute_residual(const DiffusionSystem& s, const std::vector<double>& phi, std::vector<double>& r,
                      jobs::JobSystem* jobs) {
  const auto [nx, ny, nz] = s.size;
  const std::size_t sy = nx, sz = static_cast<std::size_t>(nx) * ny;
  r.resize(s.node_count());
  detail::for_each_slice(jobs, nz, s.node_count(), [&](std::uint32_t k) {
    for (std::uint32_t j = 0; j < ny; ++j) {
      std::size_t p = s.index(0, j, k);
      for (std::uint32_t i = 0; i < nx; ++i, ++p) {
        if (!s.active[p]) {
          r[p] = 0.0;
          continue;
        }
        double off = 0.0;
        if (i > 0) off += s.link[0][p - 1] * phi[p - 1];
        if (i + 1 < nx) off += s.link[0][p] * phi[p + 1];
        if (j > 0) off += s.link[1][p - sy] * phi[p - sy];
        if (j + 1 < ny) off += s.link[1][p] * phi[p + sy];
        if (k > 0) off += s.link[2][p - sz] * phi[p - sz];
        if (k + 1 < nz) off += s.link[2][p] * phi[p + sz];
        r[p] = s.rhs[p] + off - s.diag[p] * phi[p];
      }
    }
  });
}

double active_norm(const DiffusionSystem& s, const std::vector<double>& v, jobs::JobSystem* jobs) {
  const auto [nx, ny, nz] = s.size;
  std::vector<double> slice_sum(nz, 0.0);
  detail::for_each_slice(jobs, nz, s.node_count(), [&](std::uint32_t k) {
    double sum = 0.0;
    const std::size_t begin = s.index(0, 0, k), end = begin + static_cast<std::size_t>(nx) * ny;
    for (std::size_t p = begin; p < end; ++p)
      if (s.active[p]) sum += v[p] * v[p];
    slice_sum[k] = sum;
  });
  double total = 0.0;
  for (const double x : slice_sum) total += x;
  return std::sqrt(total);
}

double relative_residual(const DiffusionSystem& s, const std::vector<double>& phi, jobs::JobSystem* jobs) {
  std::vector<double> r;
  compute_residual(s, phi, r, jobs);
  const double rn = active_norm(s, r, jobs);
  const double bn = active_norm(s, s.rhs, jobs);
  return bn > 0.0 ? rn / bn : rn;
}

void apply_known_values(const DiffusionSystem& s, std::vector<double>& phi) {
  for (std::size_t p = 0; p < s.node_count(); ++p)
    if (!s.active[p]) phi[p] = s.known[p];
}

}  // namespace brume::clouds

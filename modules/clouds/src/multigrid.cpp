// Multigrid hierarchy (semi-coarsening, rediscretised coarse links), trilinear transfers, cycles.
#include "brume/clouds/multigrid.hpp"

#include <algorithm>
#include <cmath>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/red_black_gauss_seidel.hpp"
#include "slice_loop.hpp"

namespace brume::clouds {
namespace {

using Size3 = std::array<std::uint32_t, 3>;

// Fine node i of an axis coarsened by 2 takes 3/4 of its parent i/2 and 1/4 of the parent's
// neighbour on its own side: the cell-centred linear interpolation.
struct AxisWeights {
  std::uint32_t node[2];
  double weight[2];
  int count;
};

AxisWeights axis_weights(std::uint32_t i, std::uint32_t factor, std::uint32_t coarse_n) {
  if (factor == 1) return {{i, 0}, {1.0, 0.0}, 1};
  const std::uint32_t parent = i / 2;
  AxisWeights w{{parent, 0}, {0.75, 0.0}, 1};
  if ((i & 1u) == 0u) {
    if (parent > 0) w = {{parent, parent - 1}, {0.75, 0.25}, 2};
  } else if (parent + 1 < coarse_n) {
    w = {{parent, parent + 1}, {0.75, 0.25}, 2};
  }
  return w;
}

// Mean conductance of the non-zero links along each axis.
std::array<double, 3> axis_strength(const DiffusionSystem& s) {
  std::array<double, 3> out{0, 0, 0};
  for (std::size_t a = 0; a < 3; ++a) {
    double sum = 0.0;
    std::size_t n = 0;
    for (const double c : s.link[a])
      if (c > 0.0) {
        sum += c;
        ++n;
      }
    out[a] = n > 0 ? sum / static_cast<double>(n) : 0.0;
  }
  return out;
}

std::size_t active_count(const DiffusionSystem& s) {
  return static_cast<std::size_t>(std::count(s.active.begin(), s.active.end(), std::uint8_t{1}));
}

// Axes to halve: those with at least 2 nodes whose links are within 0.4 of the strongest.
Size3 choose_factors(const DiffusionSystem& s) {
  const auto strength = axis_strength(s);
  double strongest = 0.0;
  for (std::size_t a = 0; a < 3; ++a)
    if (s.size[a] >= 2) strongest = std::max(strongest, strength[a]);
  Size3 f{1, 1, 1};
  for (std::size_t a = 0; a < 3; ++a)
    if (s.size[a] >= 2 && (strongest == 0.0 || strength[a] >= 0.4 * strongest)) f[a] = 2;
  return f;
}

DiffusionSystem coarsen(const DiffusionSystem& fine, const Size3& f) {
  Size3 cn{};
  for (std::size_t a = 0; a < 3; ++a) cn[a] = f[a] == 2 ? (fine.size[a] + 1) / 2 : fine.size[a];
  DiffusionSystem c = make_empty_system(cn);
  for (std::uint32_t k = 0; k < fine.size[2]; ++k)
    for (std::uint32_t j = 0; j < fine.size[1]; ++j)
      for (std::uint32_t i = 0; i < fine.size[0]; ++i) {
        const std::size_t p = fine.index(i, j, k);
        if (!fine.active[p]) continue;
        const std::uint32_t at[3] = {i, j, k};
        const std::size_t q = c.index(i / f[0], j / f[1], k / f[2]);
        c.active[q] = 1;
        c.sink[q] += fine.sink[p];
        for (std::size_t a = 0; a < 3; ++a) {
          const double l = fine.link[a][p];
          if (l == 0.0) continue;
          // A link between two children of the same coarse node is internal to it.
          if (at[a] / f[a] == (at[a] + 1) / f[a]) continue;
          if (f[a] == 1) {
            c.link[a][q] += l;
            continue;
          }
          // From the centre of one coarse node to the next: half the first's internal link, the
          // crossing link, half the second's internal link, in series (where an internal link
          // is missing, the crossing one stands in for it). In a uniform medium this is l / 2.
          const std::size_t stride = a == 0 ? 1 : a == 1 ? fine.size[0] : static_cast<std::size_t>(fine.size[0]) * fine.size[1];
          const double before = (at[a] % 2 == 1 && fine.link[a][p - stride] > 0.0) ? fine.link[a][p - stride] : l;
          const double after = (at[a] + 2 < fine.size[a] && fine.link[a][p + stride] > 0.0) ? fine.link[a][p + stride] : l;
          c.link[a][q] += 1.0 / (0.5 / before + 1.0 / l + 0.5 / after);
        }
      }
  finalize_system(c);
  return c;
}

// 1 / (sum of the trilinear weights of the active coarse nodes) per active fine node.
std::vector<double> inverse_weights(const DiffusionSystem& fine, const DiffusionSystem& coarse, const Size3& f) {
  std::vector<double> inv(fine.node_count(), 0.0);
  for (std::uint32_t k = 0; k < fine.size[2]; ++k)
    for (std::uint32_t j = 0; j < fine.size[1]; ++j)
      for (std::uint32_t i = 0; i < fine.size[0]; ++i) {
        const std::size_t p = fine.index(i, j, k);
        if (!fine.active[p]) continue;
        const AxisWeights wx = axis_weights(i, f[0], coarse.size[0]);
        const AxisWeights wy = axis_weights(j, f[1], coarse.size[1]);
        const AxisWeights wz = axis_weights(k, f[2], coarse.size[2]);
        double sum = 0.0;
        for (int c = 0; c < wz.count; ++c)
          for (int b = 0; b < wy.count; ++b)
            for (int a = 0; a < wx.count; ++a)
              if (coarse.active[coarse.index(wx.node[a], wy.node[b], wz.node[c])])
                sum += wx.weight[a] * wy.weight[b] * wz.weight[c];
        inv[p] = 1.0 / sum;
      }
  return inv;
}

// xf = P xc (0 at inactive fine nodes)
void prolongate(const DiffusionSystem& fs, const std::vector<double>& inv_weight, const Size3& f,
                    const DiffusionSystem& cs, const std::vector<double>& xc, std::vector<double>& xf,
                    jobs::JobSystem* jobs) {
  detail::for_each_slice(jobs, fs.size[2], fs.node_count(), [&](std::uint32_t k) {
    const AxisWeights wz = axis_weights(k, f[2], cs.size[2]);
    for (std::uint32_t j = 0; j < fs.size[1]; ++j) {
      const AxisWeights wy = axis_weights(j, f[1], cs.size[1]);
      for (std::uint32_t i = 0; i < fs.size[0]; ++i) {
        const std::size_t p = fs.index(i, j, k);
        if (!fs.active[p]) {
          xf[p] = 0.0;
          continue;
        }
        const AxisWeights wx = axis_weights(i, f[0], cs.size[0]);
        double acc = 0.0;
        for (int c = 0; c < wz.count; ++c)
          for (int b = 0; b < wy.count; ++b)
            for (int a = 0; a < wx.count; ++a) {
              const std::size_t q = cs.index(wx.node[a], wy.node[b], wz.node[c]);
              if (cs.active[q]) acc += wx.weight[a] * wy.weight[b] * wz.weight[c] * xc[q];
            }
        xf[p] = acc * inv_weight[p];
      }
    }
  });
}

// The fine nodes whose interpolation uses coarse node I along one axis, with their raw weights.
struct AxisGather {
  std::uint32_t node[4];
  double weight[4];
  int count;
};

AxisGather axis_gather(std::uint32_t I, std::uint32_t factor, std::uint32_t fine_n) {
  AxisGather g{{I, 0, 0, 0}, {1.0, 0, 0, 0}, 1};
  if (factor == 1) return g;
  g.count = 0;
  const std::int64_t base = 2 * static_cast<std::int64_t>(I);
  const std::int64_t offs[4] = {-1, 0, 1, 2};
  const double w[4] = {0.25, 0.75, 0.75, 0.25};
  for (int t = 0; t < 4; ++t) {
    const std::int64_t i = base + offs[t];
    if (i < 0 || i >= static_cast<std::int64_t>(fine_n)) continue;
    g.node[g.count] = static_cast<std::uint32_t>(i);
    g.weight[g.count] = w[t];
    ++g.count;
  }
  return g;
}

// coarse.b = P^T fine.r
void restrict_residual(const DiffusionSystem& fs, const std::vector<double>& inv_weight, const Size3& f,
                       const DiffusionSystem& cs, const std::vector<double>& rf, std::vector<double>& bc,
                       jobs::JobSystem* jobs) {
  detail::for_each_slice(jobs, cs.size[2], fs.node_count(), [&](std::uint32_t K) {
    const AxisGather gz = axis_gather(K, f[2], fs.size[2]);
    for (std::uint32_t J = 0; J < cs.size[1]; ++J) {
      const AxisGather gy = axis_gather(J, f[1], fs.size[1]);
      for (std::uint32_t I = 0; I < cs.size[0]; ++I) {
        const std::size_t q = cs.index(I, J, K);
        if (!cs.active[q]) {
          bc[q] = 0.0;
          continue;
        }
        const AxisGather gx = axis_gather(I, f[0], fs.size[0]);
        double acc = 0.0;
        for (int c = 0; c < gz.count; ++c)
          for (int b = 0; b < gy.count; ++b)
            for (int a = 0; a < gx.count; ++a) {
              const std::size_t p = fs.index(gx.node[a], gy.node[b], gz.node[c]);
              if (fs.active[p]) acc += gx.weight[a] * gy.weight[b] * gz.weight[c] * inv_weight[p] * rf[p];
            }
        bc[q] = acc;
      }
    }
  });
}

// (e . r) / (e . A e), both sums slice by slice in a fixed order; 1 when e is 0.
double energy_step(const DiffusionSystem& s, const std::vector<double>& e, const std::vector<double>& r,
                   std::vector<double>& Ae, jobs::JobSystem* jobs) {
  const auto [nx, ny, nz] = s.size;
  const std::size_t sy = nx, sz = static_cast<std::size_t>(nx) * ny;
  std::vector<double> num(nz, 0.0), den(nz, 0.0);
  detail::for_each_slice(jobs, nz, s.node_count(), [&](std::uint32_t k) {
    double a = 0.0, b = 0.0;
    for (std::uint32_t j = 0; j < ny; ++j) {
      std::size_t p = s.index(0, j, k);
      for (std::uint32_t i = 0; i < nx; ++i, ++p) {
        if (!s.active[p]) continue;
        double off = 0.0;
        if (i > 0) off += s.link[0][p - 1] * e[p - 1];
        if (i + 1 < nx) off += s.link[0][p] * e[p + 1];
        if (j > 0) off += s.link[1][p - sy] * e[p - sy];
        if (j + 1 < ny) off += s.link[1][p] * e[p + sy];
        if (k > 0) off += s.link[2][p - sz] * e[p - sz];
        if (k + 1 < nz) off += s.link[2][p] * e[p + sz];
        Ae[p] = s.diag[p] * e[p] - off;
        a += e[p] * r[p];
        b += e[p] * Ae[p];
      }
    }
    num[k] = a;
    den[k] = b;
  });
  double a = 0.0, b = 0.0;
  for (std::uint32_t k = 0; k < nz; ++k) {
    a += num[k];
    b += den[k];
  }
  return b > 0.0 ? a / b : 1.0;
}

}  // namespace

Result<Multigrid> Multigrid::build(const DiffusionSystem& fine, const MultigridSettings& settings) {
  if (!std::isfinite(settings.relaxation) || settings.relaxation <= 0.0 || settings.relaxation >= 2.0)
    return make_error(code(CloudsErrc::invalid_settings), "multigrid: relaxation: {} (must be in (0, 2))",
                      settings.relaxation);
  if (settings.pre_smooth + settings.post_smooth == 0)
    return make_error(code(CloudsErrc::invalid_settings), "multigrid: pre_smooth + post_smooth: 0 (no smoothing)");
  Multigrid mg;
  mg.settings_ = settings;
  mg.levels_.emplace_back();
  mg.levels_.back().sys = fine;
  for (;;) {
    Level& cur = mg.levels_.back();
    if (active_count(cur.sys) <= settings.coarsest_max_unknowns) break;
    const Size3 f = choose_factors(cur.sys);
    if (f[0] == 1 && f[1] == 1 && f[2] == 1) break;
    cur.factor = f;
    DiffusionSystem coarse = coarsen(cur.sys, f);
    cur.inv_weight = inverse_weights(cur.sys, coarse, f);
    mg.levels_.emplace_back();
    mg.levels_.back().sys = std::move(coarse);
  }
  mg.fine_active_ = static_cast<double>(std::max<std::size_t>(1, active_count(mg.levels_.front().sys)));
  for (Level& l : mg.levels_) {
    l.weight = static_cast<double>(active_count(l.sys)) / mg.fine_active_;
    l.e.assign(l.sys.node_count(), 0.0);
    l.Ae.assign(l.sys.node_count(), 0.0);
    l.b.assign(l.sys.node_count(), 0.0);
    l.x.assign(l.sys.node_count(), 0.0);
    l.r.assign(l.sys.node_count(), 0.0);
  }

  // Dense Cholesky of the coarsest level: exact there, and deterministic.
  const DiffusionSystem& cs = mg.levels_.back().sys;
  std::vector<std::size_t> slot(cs.node_count(), 0);
  for (std::size_t p = 0; p < cs.node_count(); ++p)
    if (cs.active[p]) {
      slot[p] = mg.coarse_unknowns_.size();
      mg.coarse_unknowns_.push_back(p);
    }
  const std::size_t m = mg.coarse_unknowns_.size();
  if (m > 4096)
    return make_error(code(CloudsErrc::coarsest_level_too_large), "multigrid: {} unknowns left on the coarsest level (no axis can be coarsened); at most 4096 are solved directly", m);
  std::vector<double>& L = mg.cholesky_;
  L.assign(m * m, 0.0);
  const std::size_t stride[3] = {1, cs.size[0], static_cast<std::size_t>(cs.size[0]) * cs.size[1]};
  for (std::size_t u = 0; u < m; ++u) {
    const std::size_t p = mg.coarse_unknowns_[u];
    L[u * m + u] = cs.diag[p];
    for (std::size_t a = 0; a < 3; ++a) {
      const double c = cs.link[a][p];
      if (c == 0.0) continue;
      const std::size_t v = slot[p + stride[a]];
      L[std::max(u, v) * m + std::min(u, v)] -= c;
    }
  }
  for (std::size_t j = 0; j < m; ++j) {
    const double a = L[j * m + j];
    double d = a;
    for (std::size_t t = 0; t < j; ++t) d -= L[j * m + t] * L[j * m + t];
    // A singular M-matrix leaves a pivot of rounding size where a regular one keeps a fraction of
    // its diagonal; 1e-12 separates the two for any grid this level can hold.
    if (!(d > 1e-12 * a))
      return make_error(
          code(CloudsErrc::singular_system), "multigrid: the matrix is singular: some connected part of the domain has no absorption (sigma_a = 0), "
          "no Dirichlet and no Robin boundary, so its solution is not unique");
    const double ljj = std::sqrt(d);
    L[j * m + j] = ljj;
    for (std::size_t i = j + 1; i < m; ++i) {
      double s = L[i * m + j];
      for (std::size_t t = 0; t < j; ++t) s -= L[i * m + t] * L[j * m + t];
      L[i * m + j] = s / ljj;
    }
  }
  return mg;
}

void Multigrid::set_rhs(const std::vector<double>& rhs) { levels_.front().sys.rhs = rhs; }

void Multigrid::coarse_solve() {
  // x += A^-1 (b - A x): on a coarse level x is 0 and this is the plain solve; when the finest
  // level is also the coarsest, repeated cycles are iterative refinement.
  Level& l = levels_.back();
  std::swap(l.sys.rhs, l.b);
  compute_residual(l.sys, l.x, l.r);
  std::swap(l.sys.rhs, l.b);
  const std::size_t m = coarse_unknowns_.size();
  std::vector<double> y(m);
  for (std::size_t i = 0; i < m; ++i) {
    double s = l.r[coarse_unknowns_[i]];
    for (std::size_t t = 0; t < i; ++t) s -= cholesky_[i * m + t] * y[t];
    y[i] = s / cholesky_[i * m + i];
  }
  for (std::size_t ii = m; ii-- > 0;) {
    double s = y[ii];
    for (std::size_t t = ii + 1; t < m; ++t) s -= cholesky_[t * m + ii] * y[t];
    y[ii] = s / cholesky_[ii * m + ii];
  }
  for (std::size_t i = 0; i < m; ++i) l.x[coarse_unknowns_[i]] += y[i];
  // The residual, then the two triangular solves' m^2 multiply-adds at 7 a row.
  work_ += l.weight + static_cast<double>(m * m) / (7.0 * fine_active_);
}

void Multigrid::cycle(std::size_t level, CycleType type, jobs::JobSystem* jobs) {
  if (level + 1 == levels_.size()) {
    coarse_solve();
    return;
  }
  Level& l = levels_[level];
  Level& c = levels_[level + 1];
  for (std::uint32_t s = 0; s < settings_.pre_smooth; ++s) red_black_sweep(l.sys, l.b, l.x, settings_.relaxation, jobs);
  {
    // The residual of this level's equation, against this level's right-hand side.
    DiffusionSystem& sys = l.sys;
    std::swap(sys.rhs, l.b);
    compute_residual(sys, l.x, l.r, jobs);
    std::swap(sys.rhs, l.b);
  }
  restrict_residual(l.sys, l.inv_weight, l.factor, c.sys, l.r, c.b, jobs);
  std::fill(c.x.begin(), c.x.end(), 0.0);
  switch (type) {
    case CycleType::v: cycle(level + 1, CycleType::v, jobs); break;
    case CycleType::w:
      cycle(level + 1, CycleType::w, jobs);
      cycle(level + 1, CycleType::w, jobs);
      break;
    case CycleType::f:
      cycle(level + 1, CycleType::f, jobs);
      cycle(level + 1, CycleType::v, jobs);
      break;
  }
  // The interpolated correction e, scaled by the step that minimises the error's energy norm
  // along it, alpha = (e . r) / (e . A e): with the geometric transfers the coarse equation is
  // only an approximation of the fine one where D jumps by orders of magnitude (thin cloud
  // edges), and the plain correction can then overshoot; the scaled one never increases the
  // energy norm of the error.
  prolongate(l.sys, l.inv_weight, l.factor, c.sys, c.x, l.e, jobs);
  const double alpha = energy_step(l.sys, l.e, l.r, l.Ae, jobs);
  for (std::size_t p = 0; p < l.x.size(); ++p) l.x[p] += alpha * l.e[p];
  for (std::uint32_t s = 0; s < settings_.post_smooth; ++s) red_black_sweep(l.sys, l.b, l.x, settings_.relaxation, jobs);
  // pre + post sweeps, the residual, restriction, prolongation, A e.
  work_ += l.weight * (settings_.pre_smooth + settings_.post_smooth + 4.0);
}

SolveReport Multigrid::solve(const SolveSettings& settings, jobs::JobSystem* jobs) {
  Level& top = levels_.front();
  top.b = top.sys.rhs;
  std::fill(top.x.begin(), top.x.end(), 0.0);
  SolveReport report;
  work_ = 0.0;
  const double bn = active_norm(top.sys, top.b, jobs);
  auto relative = [&] {
    work_ += top.weight;
    compute_residual(top.sys, top.x, top.r, jobs);
    const double rn = active_norm(top.sys, top.r, jobs);
    return bn > 0.0 ? rn / bn : rn;
  };
  double res = relative();
  report.residual_history.push_back(res);
  while (res > settings.tolerance && report.iterations < settings.max_iterations) {
    cycle(0, settings_.cycle, jobs);
    ++report.iterations;
    res = relative();
    report.residual_history.push_back(res);
  }
  report.converged = res <= settings.tolerance;
  report.work_sweeps = work_;
  report.phi = top.x;
  apply_known_values(top.sys, report.phi);
  return report;
}

}  // namespace brume::clouds

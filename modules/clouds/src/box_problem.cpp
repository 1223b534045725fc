// Vertex-centred finite-volume assembly of a BoxProblem, and interpolation of its solution.
#include "brume/clouds/box_problem.hpp"

#include "brume/clouds/clouds_error.hpp"

#include <algorithm>
#include <cmath>

namespace brume::clouds {
namespace {

// Above this the system would not fit in memory on the machines the tool runs on.
constexpr std::uint64_t kMaxNodes = 64ull << 20;

double mean(FaceMean m, double a, double b) {
  return m == FaceMean::harmonic ? 2.0 * a * b / (a + b) : 0.5 * (a + b);
}

double at_node(const std::vector<double>& v, std::size_t p) { return v.size() == 1 ? v[0] : v[p]; }

Status validate_field(const std::vector<double>& v, std::size_t nodes, const char* name, bool positive) {
  if (v.size() != 1 && v.size() != nodes)
    return make_error(code(CloudsErrc::invalid_problem), "{}: {} values for {} nodes (give one value or one per node)", name, v.size(), nodes);
  for (std::size_t p = 0; p < v.size(); ++p) {
    const bool ok = std::isfinite(v[p]) && (positive ? v[p] > 0.0 : v[p] >= 0.0);
    if (!ok) return make_error(code(CloudsErrc::invalid_problem), "{}: {} at node {} (must be finite and {})", name, v[p], p, positive ? "> 0" : ">= 0");
  }
  return {};
}

}  // namespace

Status validate(const BoxProblem& p) {
  for (std::size_t a = 0; a < 3; ++a)
    if (p.cells[a] < 1) return make_error(code(CloudsErrc::invalid_problem), "size: {} cells along {} (need at least 1)", p.cells[a], "xyz"[a]);
  const auto n = p.nodes();
  const std::uint64_t nodes = std::uint64_t{n[0]} * n[1] * n[2];
  if (nodes > kMaxNodes) return make_error(code(CloudsErrc::invalid_problem), "size: {} nodes, more than the {} this solver accepts", nodes, kMaxNodes);
  if (!(std::isfinite(p.h) && p.h > 0.0)) return make_error(code(CloudsErrc::invalid_problem), "h: {} (must be finite and > 0)", p.h);
  if (auto s = validate_field(p.diffusion, nodes, "D", true); !s) return s;
  if (auto s = validate_field(p.absorption, nodes, "sigma_a", false); !s) return s;
  if (!p.source_density.empty()) {
    if (p.source_density.size() != nodes)
      return make_error(code(CloudsErrc::invalid_problem), "source_density: {} values for {} nodes", p.source_density.size(), nodes);
    for (std::size_t i = 0; i < nodes; ++i)
      if (!std::isfinite(p.source_density[i])) return make_error(code(CloudsErrc::invalid_problem), "source_density: not finite at node {}", i);
  }
  bool has_sink_face = false;
  for (std::size_t f = 0; f < 6; ++f) {
    const FaceCondition& c = p.faces[f];
    if (c.type == FaceCondition::Type::dirichlet) {
      if (!std::isfinite(c.value)) return make_error(code(CloudsErrc::invalid_problem), "boundary.{}.value: {} (must be finite)", kFaceNames[f], c.value);
      has_sink_face = true;
    } else if (c.type == FaceCondition::Type::robin) {
      if (!(std::isfinite(c.A) && c.A > 0.0))
        return make_error(code(CloudsErrc::invalid_problem), "boundary.{}.A: {} (must be finite and > 0)", kFaceNames[f], c.A);
      has_sink_face = true;
    }
  }
  for (std::size_t i = 0; i < p.sources.size(); ++i) {
    const PointSource& s = p.sources[i];
    for (std::size_t a = 0; a < 3; ++a)
      if (s.node[a] >= n[a])
        return make_error(code(CloudsErrc::invalid_problem), "sources[{}].index: {} along {} is outside the nodes 0..{}", i, s.node[a], "xyz"[a], n[a] - 1);
    if (!std::isfinite(s.strength)) return make_error(code(CloudsErrc::invalid_problem), "sources[{}].Q: {} (must be finite)", i, s.strength);
    for (std::size_t f = 0; f < 6; ++f) {
      const std::size_t a = f / 2;
      const std::uint32_t face_index = (f % 2 == 0) ? 0u : p.cells[a];
      if (p.faces[f].type == FaceCondition::Type::dirichlet && s.node[a] == face_index)
        return make_error(code(CloudsErrc::invalid_problem), "sources[{}].index: the node lies on the dirichlet face {}, whose value is fixed", i, kFaceNames[f]);
    }
  }
  const bool absorbs = std::any_of(p.absorption.begin(), p.absorption.end(), [](double x) { return x > 0.0; });
  if (!absorbs && !has_sink_face)
    return make_error(code(CloudsErrc::invalid_problem), "boundary: sigma_a is 0 everywhere and no face is dirichlet or robin: the solution is not unique");
  return {};
}

DiffusionSystem assemble_box_problem(const BoxProblem& p) {
  const auto n = p.nodes();
  DiffusionSystem s = make_empty_system(n);
  std::vector<std::uint8_t> fixed(s.node_count(), 0);
  for (std::size_t f = 0; f < 6; ++f) {
    if (p.faces[f].type != FaceCondition::Type::dirichlet) continue;
    const std::size_t a = f / 2;
    const std::uint32_t face_index = (f % 2 == 0) ? 0u : p.cells[a];
    for (std::uint32_t k = 0; k < n[2]; ++k)
      for (std::uint32_t j = 0; j < n[1]; ++j)
        for (std::uint32_t i = 0; i < n[0]; ++i) {
          const std::uint32_t at[3] = {i, j, k};
          const std::size_t q = s.index(i, j, k);
          if (at[a] != face_index || fixed[q]) continue;
          fixed[q] = 1;
          s.known[q] = p.faces[f].value;
        }
  }
  const double h = p.h;
  auto half = [&](std::size_t a, std::uint32_t idx) { return (idx == 0 || idx == p.cells[a]) ? 0.5 : 1.0; };
  const std::size_t stride[3] = {1, n[0], static_cast<std::size_t>(n[0]) * n[1]};
  for (std::uint32_t k = 0; k < n[2]; ++k)
    for (std::uint32_t j = 0; j < n[1]; ++j)
      for (std::uint32_t i = 0; i < n[0]; ++i) {
        const std::uint32_t at[3] = {i, j, k};
        const std::size_t q = s.index(i, j, k);
        const double share[3] = {half(0, i), half(1, j), half(2, k)};
        if (!fixed[q]) {
          s.active[q] = 1;
          const double volume = h * h * h * share[0] * share[1] * share[2];
          s.sink[q] += at_node(p.absorption, q) * volume;
          if (!p.source_density.empty()) s.rhs[q] += p.source_density[q] * volume;
          for (std::size_t f = 0; f < 6; ++f) {
            const std::size_t a = f / 2;
            const std::uint32_t face_index = (f % 2 == 0) ? 0u : p.cells[a];
            if (p.faces[f].type != FaceCondition::Type::robin || at[a] != face_index) continue;
            const double area = h * h * share[(a + 1) % 3] * share[(a + 2) % 3];
            s.sink[q] += area / (2.0 * p.faces[f].A);
          }
        }
        for (std::size_t a = 0; a < 3; ++a) {
          if (at[a] + 1 >= n[a]) continue;
          const std::size_t r = q + stride[a];
          const double area = h * h * share[(a + 1) % 3] * share[(a + 2) % 3];
          const double c = mean(p.face_mean, at_node(p.diffusion, q), at_node(p.diffusion, r)) * area / h;
          if (!fixed[q] && !fixed[r]) {
            s.link[a][q] = c;
          } else if (!fixed[q]) {
            s.sink[q] += c;
            s.rhs[q] += c * s.known[r];
          } else if (!fixed[r]) {
            s.sink[r] += c;
            s.rhs[r] += c * s.known[q];
          }
        }
      }
  for (const PointSource& src : p.sources) s.rhs[s.index(src.node[0], src.node[1], src.node[2])] += src.strength;
  finalize_system(s);
  return s;
}

double interpolate_at(const BoxProblem& p, const std::vector<double>& phi, std::array<double, 3> m) {
  const auto n = p.nodes();
  std::uint32_t base[3];
  double frac[3];
  for (std::size_t a = 0; a < 3; ++a) {
    const double t = std::clamp(m[a] / p.h, 0.0, static_cast<double>(p.cells[a]));
    const auto i0 = std::min(static_cast<std::uint32_t>(t), p.cells[a] - 1);
    base[a] = i0;
    frac[a] = t - static_cast<double>(i0);
  }
  double v = 0.0;
  for (std::uint32_t c = 0; c < 8; ++c) {
    double w = 1.0;
    std::uint32_t at[3];
    for (std::size_t a = 0; a < 3; ++a) {
      const bool up = ((c >> a) & 1u) != 0u;
      at[a] = base[a] + (up ? 1u : 0u);
      w *= up ? frac[a] : 1.0 - frac[a];
    }
    if (w != 0.0) v += w * phi[(static_cast<std::size_t>(at[2]) * n[1] + at[1]) * n[0] + at[0]];
  }
  return v;
}

}  // namespace brume::clouds

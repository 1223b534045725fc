// Marching tetrahedra with edge-shared vertices (see marching_tetrahedra.hpp).
#include "brume/scene/marching_tetrahedra.hpp"

#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <unordered_map>

namespace brume::scene {
namespace {

// Cube corners: bit 0 = +x, bit 1 = +y, bit 2 = +z. The six tetrahedra share the 0-7 diagonal
// and walk round it: (0, 7, a, b) for consecutive corners a, b of the path 1-3-2-6-4-5-1.
constexpr int kTets[6][4] = {{0, 7, 1, 3}, {0, 7, 3, 2}, {0, 7, 2, 6}, {0, 7, 6, 4}, {0, 7, 4, 5}, {0, 7, 5, 1}};

}  // namespace

Primitive polygonise(const IsoGrid& g, const std::function<float(glm::vec3)>& field, float iso) {
  BRUME_ASSERT(g.points[0] >= 2 && g.points[1] >= 2 && g.points[2] >= 2, "an iso grid needs 2 points per axis");
  const std::uint64_t nx = g.points[0], ny = g.points[1], nz = g.points[2];
  auto id = [&](std::uint64_t x, std::uint64_t y, std::uint64_t z) { return (z * ny + y) * nx + x; };
  auto pos = [&](std::uint64_t i) {
    const std::uint64_t x = i % nx, y = (i / nx) % ny, z = i / (nx * ny);
    return g.origin_m + g.spacing_m * glm::vec3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
  };
  std::vector<float> value(nx * ny * nz);
  for (std::uint64_t i = 0; i < value.size(); ++i) value[i] = field(pos(i)) - iso;
  auto gradient = [&](glm::vec3 p) {
    // Central differences of the field itself at the vertex: smoother than the grid's.
    const float h = 0.25f * g.spacing_m;
    return glm::vec3(field(p + glm::vec3(h, 0, 0)) - field(p - glm::vec3(h, 0, 0)),
                     field(p + glm::vec3(0, h, 0)) - field(p - glm::vec3(0, h, 0)),
                     field(p + glm::vec3(0, 0, h)) - field(p - glm::vec3(0, 0, h)));
  };

  Primitive out;
  std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex;
  const std::uint64_t n_points = nx * ny * nz;
  auto vertex_on = [&](std::uint64_t a, std::uint64_t b) {
    if (a > b) std::swap(a, b);
    const float va = value[a], vb = value[b];
    const float t = va / (va - vb);  // va, vb have opposite signs (or one is 0): t in [0, 1]
    // Every tetrahedron edge joins two grid points; the pair names it uniquely. A crossing at
    // (or within 1e-6 of) a grid point is that point's vertex, shared by all its edges: the
    // triangles that collapse there are dropped, which keeps the mesh manifold.
    std::uint64_t key = a * n_points + b;
    if (t < 1e-6f) key = n_points * n_points + a;
    else if (t > 1.0f - 1e-6f) key = n_points * n_points + b;
    const auto [it, added] = edge_vertex.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
    if (added) {
      const glm::vec3 p = t < 1e-6f ? pos(a) : t > 1.0f - 1e-6f ? pos(b) : pos(a) + (pos(b) - pos(a)) * t;
      const glm::vec3 n = -gradient(p);
      const float len = glm::length(n);
      out.positions.push_back(p);
      out.normals.push_back(len > 0.0f ? n / len : glm::vec3(0, 1, 0));
    }
    return it->second;
  };
  // `away` points from the inside corners towards the outside ones: the face normal must agree,
  // which orients every triangle from the tetrahedron's own geometry (consistent across cells).
  auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, glm::vec3 away) {
    if (a == b || b == c || a == c) return;  // collapsed onto a grid point
    const glm::vec3 fn = glm::cross(out.positions[b] - out.positions[a], out.positions[c] - out.positions[a]);
    if (glm::dot(fn, away) < 0.0f) std::swap(b, c);
    out.indices.insert(out.indices.end(), {a, b, c});
  };

  for (std::uint64_t z = 0; z + 1 < nz; ++z) {
    for (std::uint64_t y = 0; y + 1 < ny; ++y) {
      for (std::uint64_t x = 0; x + 1 < nx; ++x) {
        std::array<std::uint64_t, 8> corner;
        int inside_count = 0;
        for (int c = 0; c < 8; ++c) {
          corner[static_cast<std::size_t>(c)] = id(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
          inside_count += value[corner[static_cast<std::size_t>(c)]] >= 0.0f ? 1 : 0;
        }
        if (inside_count == 0 || inside_count == 8) continue;
        for (const auto& tet : kTets) {
          std::array<std::uint64_t, 4> in{}, outv{};
          int ni = 0, no = 0;
          for (int k : tet) {
            const std::uint64_t v = corner[static_cast<std::size_t>(k)];
            if (value[v] >= 0.0f) in[static_cast<std::size_t>(ni++)] = v;
            else outv[static_cast<std::size_t>(no++)] = v;
          }
          if (ni == 1 || ni == 3) {
            // One corner separated from three: one triangle on the three edges leaving it.
            const std::uint64_t lone = ni == 1 ? in[0] : outv[0];
            const auto& others = ni == 1 ? outv : in;
            const glm::vec3 rest = (pos(others[0]) + pos(others[1]) + pos(others[2])) / 3.0f;
            const glm::vec3 away = ni == 1 ? rest - pos(lone) : pos(lone) - rest;
            emit(vertex_on(lone, others[0]), vertex_on(lone, others[1]), vertex_on(lone, others[2]), away);
          } else if (ni == 2) {
            // Two and two: a quad on the four crossing edges (a cycle: consecutive ones share a
            // corner), cut into two triangles.
            const std::uint32_t a = vertex_on(in[0], outv[0]), b = vertex_on(in[0], outv[1]);
            const std::uint32_t c = vertex_on(in[1], outv[1]), d = vertex_on(in[1], outv[0]);
            const glm::vec3 away = pos(outv[0]) + pos(outv[1]) - pos(in[0]) - pos(in[1]);
            emit(a, b, c, away);
            emit(a, c, d, away);
          }
        }
      }
    }
  }
  return out;
}

}  // namespace brume::scene

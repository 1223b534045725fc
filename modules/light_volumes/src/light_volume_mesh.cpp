// Building the closed light-volume mesh of a shadow face and intersecting a ray with it.
#include "brume/light_volumes/light_volume_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

#include "brume/math/constants.hpp"

namespace brume::light_volumes {
namespace {

using Tri = std::array<std::uint32_t, 3>;

// The grid boundary as directed edges, counter-clockwise in (u, v): bottom, right, top, left.
std::vector<std::array<std::uint32_t, 2>> boundary_edges(std::uint32_t r) {
  std::vector<std::array<std::uint32_t, 2>> e;
  auto id = [r](std::uint32_t i, std::uint32_t j) { return j * r + i; };
  for (std::uint32_t i = 0; i + 1 < r; ++i) e.push_back({id(i, 0), id(i + 1, 0)});
  for (std::uint32_t j = 0; j + 1 < r; ++j) e.push_back({id(r - 1, j), id(r - 1, j + 1)});
  for (std::uint32_t i = r - 1; i > 0; --i) e.push_back({id(i, r - 1), id(i - 1, r - 1)});
  for (std::uint32_t j = r - 1; j > 0; --j) e.push_back({id(0, j), id(0, j - 1)});
  return e;
}

}  // namespace

LightVolumeMesh build_light_volume_mesh(const ShadowFace& face) {
  LightVolumeMesh m;
  const std::uint32_t r = face.resolution;
  m.vertices.reserve(std::size_t{r} * r + 4 * r);
  for (std::uint32_t j = 0; j < r; ++j)
    for (std::uint32_t i = 0; i < r; ++i)
      m.vertices.push_back(texel_world(face, i, j, face.depth[std::size_t{j} * r + i]));
  for (std::uint32_t j = 0; j + 1 < r; ++j)
    for (std::uint32_t i = 0; i + 1 < r; ++i) {
      const std::uint32_t v00 = j * r + i, v10 = v00 + 1, v01 = v00 + r, v11 = v01 + 1;
      m.triangles.push_back({v00, v10, v11});
      m.triangles.push_back({v00, v11, v01});
    }
  const auto edges = boundary_edges(r);
  if (!face.orthographic) {
    // The apex is the matrix's own centre of projection (clip x = y = w = 0), which the float record's
    // light position misses by its rounding: so the side faces lie exactly in the frustum's planes.
    const glm::dvec4 c = face.inv_view_proj * glm::dvec4(0.0, 0.0, 1.0, 0.0);
    const auto apex = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back(glm::dvec3(c) / c.w);
    for (const auto& e : edges) m.triangles.push_back({e[1], e[0], apex});
  } else {
    // Near copies of the boundary vertices (window depth 0), side quads to them, and the near cap.
    std::vector<std::uint32_t> near_of(std::size_t{r} * r, 0);
    for (const auto& e : edges) {
      const std::uint32_t v = e[0];
      near_of[v] = static_cast<std::uint32_t>(m.vertices.size());
      m.vertices.push_back(texel_world(face, v % r, v / r, 0.0));
    }
    for (const auto& e : edges) {
      m.triangles.push_back({e[1], e[0], near_of[e[0]]});
      m.triangles.push_back({e[1], near_of[e[0]], near_of[e[1]]});
    }
    const std::uint32_t c00 = near_of[0], c10 = near_of[r - 1], c01 = near_of[(r - 1) * r],
                        c11 = near_of[(r - 1) * r + r - 1];
    m.triangles.push_back({c00, c01, c11});  // clockwise in (u, v): the cap faces the other way from the surface
    m.triangles.push_back({c00, c11, c10});
  }
  if (enclosed_volume(m) < 0.0)
    for (Tri& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

double winding_number(const LightVolumeMesh& mesh, glm::dvec3 p) {
  // Σ of each triangle's signed solid angle seen from p (Van Oosterom & Strackee) over 4π.
  double sum = 0.0;
  for (const Tri& t : mesh.triangles) {
    const glm::dvec3 a = mesh.vertices[t[0]] - p, b = mesh.vertices[t[1]] - p, c = mesh.vertices[t[2]] - p;
    const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
    const double num = glm::dot(a, glm::cross(b, c));
    const double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
    sum += 2.0 * std::atan2(num, den);
  }
  return sum * math::kInvFourPi;
}

double enclosed_volume(const LightVolumeMesh& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  const glm::dvec3 o = mesh.vertices[0];  // any origin; relative coordinates keep the digits
  double six_v = 0.0;
  for (const Tri& t : mesh.triangles)
    six_v += glm::dot(mesh.vertices[t[0]] - o, glm::cross(mesh.vertices[t[1]] - o, mesh.vertices[t[2]] - o));
  return six_v / 6.0;
}

std::vector<LitInterval> lit_intervals(const LightVolumeMesh& mesh, glm::dvec3 eye, glm::dvec3 dir, double length) {
  struct Hit {
    double x;
    bool exit;
  };
  std::vector<Hit> hits;
  for (const Tri& t : mesh.triangles) {
    // Möller–Trumbore, both sides; the orientation tells entry from exit.
    const glm::dvec3 p0 = mesh.vertices[t[0]];
    const glm::dvec3 e1 = mesh.vertices[t[1]] - p0, e2 = mesh.vertices[t[2]] - p0;
    const glm::dvec3 pv = glm::cross(dir, e2);
    const double det = glm::dot(e1, pv);
    if (det == 0.0) continue;  // the ray in the triangle's plane: it grazes, neither enters nor leaves
    const double inv = 1.0 / det;
    const glm::dvec3 tv = eye - p0;
    const double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(dir, qv) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double x = glm::dot(e2, qv) * inv;
    if (!(x > 0.0)) continue;
    // det = dot(e1, dir x e2) = −dot(dir, e1 x e2): det < 0 means dir along the outward normal.
    hits.push_back({x, det < 0.0});
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.x < b.x; });
  // Inside count along the ray: the eye's winding number, +1 per entry, −1 per exit. A crossing of
  // the same kind as the one before at the same distance (to rounding) is the ray through an edge
  // two triangles share: counted once. Entry and exit at one distance (a volume of no thickness,
  // where the stored depth is the near plane) cancel in either order.
  int count = winding_number(mesh, eye) > 0.5 ? 1 : 0;
  std::vector<LitInterval> lit;
  double start = 0.0;
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const Hit& h = hits[k];
    if (k > 0 && hits[k - 1].exit == h.exit && h.x - hits[k - 1].x <= 1e-9 * (1.0 + h.x)) continue;
    const int before = count;
    count += h.exit ? -1 : 1;
    if (before <= 0 && count > 0) start = h.x;
    if (before > 0 && count <= 0 && h.x > start) lit.push_back({start, h.x});
  }
  return clip_lit_intervals(lit, length);
}

}  // namespace brume::light_volumes

// Parametric meshes: every vertex carries a normal, a UV and a tangent, ready for the RHI.
#include "geometry.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "brume/scene/mesh_ops.hpp"

namespace brume::scene::geometry {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

void quad(Primitive& p, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  p.indices.insert(p.indices.end(), {a, b, c, a, c, d});
}

// Grid of (nu + 1) x (nv + 1) vertices from f(u, v). The quads' winding gives the face normal
// d/dv x d/du, so the caller orients f such that this points outward; vertex normals use the same.
Primitive grid(const std::function<glm::vec3(float, float)>& f, int nu, int nv) {
  Primitive p;
  const float eps = 1e-3f;
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(nu), v = static_cast<float>(j) / static_cast<float>(nv);
      const glm::vec3 pos = f(u, v);
      // Central differences, pulled inside [0, 1] at the borders; at a pole (zero du) the
      // v-direction and the radial direction give the normal instead.
      const float u0 = std::max(u - eps, 0.0f), u1 = std::min(u + eps, 1.0f);
      const float v0 = std::max(v - eps, 0.0f), v1 = std::min(v + eps, 1.0f);
      const glm::vec3 du = f(u1, v) - f(u0, v), dv = f(u, v1) - f(u, v0);
      glm::vec3 n = glm::cross(dv, du);
      if (glm::length(n) < 1e-10f) n = glm::length(pos) > 0.0f ? pos : glm::vec3(0, 1, 0);
      p.positions.push_back(pos);
      p.normals.push_back(glm::normalize(n));
      p.uvs.emplace_back(u, v);
    }
  }
  const auto row = static_cast<std::uint32_t>(nu + 1);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const auto a = static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
      quad(p, a, a + row, a + row + 1, a + 1);
    }
  }
  return p;
}

}  // namespace

void append(Primitive& a, const Primitive& b, glm::vec3 offset_m) {
  const auto base = static_cast<std::uint32_t>(a.positions.size());
  for (const glm::vec3& v : b.positions) a.positions.push_back(v + offset_m);
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  a.uvs.insert(a.uvs.end(), b.uvs.begin(), b.uvs.end());
  a.tangents.insert(a.tangents.end(), b.tangents.begin(), b.tangents.end());
  for (std::uint32_t i : b.indices) a.indices.push_back(base + i);
}

Primitive box(glm::vec3 h) {
  Primitive p;
  // Each face: normal n, and two in-plane axes s, t with s x t = n (counter-clockwise outside).
  const glm::vec3 faces[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                 {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                 {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  for (const auto& f : faces) {
    const auto base = static_cast<std::uint32_t>(p.positions.size());
    const glm::vec3 n = f[0], s = f[1], t = f[2];
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      p.positions.push_back(h * (n + s * c[0] + t * c[1]));
      p.normals.push_back(n);
      p.uvs.emplace_back(0.5f * (c[0] + 1.0f), 0.5f * (1.0f - c[1]));
    }
    quad(p, base, base + 1, base + 2, base + 3);
  }
  compute_tangents(p);
  return p;
}

Primitive plane(float sx, float sz, int nx, int nz) {
  // d/dv x d/du = +Z x +X = +Y: the plane faces up.
  Primitive p = grid([&](float u, float v) { return glm::vec3((u - 0.5f) * sx, 0.0f, (v - 0.5f) * sz); }, nx, nz);
  compute_tangents(p);
  return p;
}

Primitive cylinder(float r, float height, int segments, int rings) {
  // u around from +X towards +Z, v up: d/dv x d/du = +Y x +Z = +X at u = 0, outward.
  Primitive p = grid(
      [&](float u, float v) {
        const float a = 2.0f * kPi * u;
        return glm::vec3(r * std::cos(a), height * v, r * std::sin(a));
      },
      segments, rings);
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap == 0 ? 0.0f : height;
    const glm::vec3 n(0.0f, cap == 0 ? -1.0f : 1.0f, 0.0f);
    const auto centre = static_cast<std::uint32_t>(p.positions.size());
    p.positions.emplace_back(0.0f, y, 0.0f);
    p.normals.push_back(n);
    p.uvs.emplace_back(0.5f, 0.5f);
    for (int i = 0; i <= segments; ++i) {
      const float a = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
      p.positions.emplace_back(r * std::cos(a), y, r * std::sin(a));
      p.normals.push_back(n);
      p.uvs.emplace_back(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a));
    }
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(i);
      // Angle grows from +X to +Z, clockwise seen from +Y: the top cap reverses it.
      if (cap == 0) p.indices.insert(p.indices.end(), {centre, a, a + 1});
      else p.indices.insert(p.indices.end(), {centre, a + 1, a});
    }
  }
  compute_tangents(p);
  return p;
}

Primitive revolved(const std::function<float(float, float)>& radius, int segments, int rings) {
  Primitive p = grid(
      [&](float u, float v) {
        const float phi = 2.0f * kPi * u, theta = kPi * v;
        const glm::vec3 dir(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
        return radius(theta, phi) * dir;
      },
      segments, rings);
  compute_tangents(p);
  return p;
}

Primitive sphere(float r, int segments, int rings) {
  return revolved([r](float, float) { return r; }, segments, rings);
}

Primitive pumpkin(float r, int ribs, float rib_depth, float squash, int segments, int rings) {
  Primitive p = revolved(
      [=](float theta, float phi) {
        // Ribs fade out towards the poles (sin theta), as on a real pumpkin.
        const float rib = 1.0f - rib_depth * std::pow(std::abs(std::sin(0.5f * static_cast<float>(ribs) * phi)), 0.6f) *
                                     std::sin(theta);
        return r * rib;
      },
      segments, rings);
  for (auto& v : p.positions) v.y *= squash;
  // Squashing scales y: normals transform by the inverse transpose, i.e. n.y / squash.
  for (auto& n : p.normals) n = glm::normalize(glm::vec3(n.x, n.y / squash, n.z));
  compute_tangents(p);
  return p;
}

Primitive pyramid(float half, float height) {
  Primitive p;
  const glm::vec3 apex(0.0f, height, 0.0f);
  const glm::vec3 c[4] = {{-half, 0, half}, {half, 0, half}, {half, 0, -half}, {-half, 0, -half}};
  for (int i = 0; i < 4; ++i) {
    const glm::vec3 a = c[i], b = c[(i + 1) % 4];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, apex - a));
    const auto base = static_cast<std::uint32_t>(p.positions.size());
    p.positions.insert(p.positions.end(), {a, b, apex});
    p.normals.insert(p.normals.end(), {n, n, n});
    p.uvs.insert(p.uvs.end(), {glm::vec2(0, 1), glm::vec2(1, 1), glm::vec2(0.5f, 0)});
    p.indices.insert(p.indices.end(), {base, base + 1, base + 2});
  }
  compute_tangents(p);
  return p;
}

}  // namespace brume::scene::geometry

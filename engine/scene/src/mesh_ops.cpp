// Normals and tangents from triangle lists.
#include "brume/scene/mesh_ops.hpp"

#include <cmath>
#include <glm/geometric.hpp>

namespace brume::scene {
namespace {

glm::vec3 any_perpendicular(glm::vec3 n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

}  // namespace

void compute_normals(Primitive& p) {
  std::vector<glm::vec3> acc(p.positions.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const std::uint32_t a = p.indices[t], b = p.indices[t + 1], c = p.indices[t + 2];
    const glm::vec3 n = glm::cross(p.positions[b] - p.positions[a], p.positions[c] - p.positions[a]);
    acc[a] += n;
    acc[b] += n;
    acc[c] += n;
  }
  p.normals.resize(p.positions.size());
  for (std::size_t i = 0; i < acc.size(); ++i) {
    const float len = glm::length(acc[i]);
    p.normals[i] = len > 0.0f && std::isfinite(len) ? acc[i] / len : glm::vec3(0, 1, 0);
  }
}

void compute_tangents(Primitive& p) {
  const std::size_t n = p.positions.size();
  if (p.uvs.size() != n || p.normals.size() != n) return;
  std::vector<glm::vec3> tan(n, glm::vec3(0.0f)), bit(n, glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const std::uint32_t i0 = p.indices[t], i1 = p.indices[t + 1], i2 = p.indices[t + 2];
    const glm::vec3 e1 = p.positions[i1] - p.positions[i0], e2 = p.positions[i2] - p.positions[i0];
    const glm::vec2 d1 = p.uvs[i1] - p.uvs[i0], d2 = p.uvs[i2] - p.uvs[i0];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-12f) continue;
    const float r = 1.0f / det;
    const glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
    const glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
    for (std::uint32_t i : {i0, i1, i2}) {
      tan[i] += sdir;
      bit[i] += tdir;
    }
  }
  p.tangents.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec3 nn = p.normals[i];
    glm::vec3 t = tan[i] - nn * glm::dot(nn, tan[i]);
    const float len = glm::length(t);
    t = len > 1e-12f && std::isfinite(len) ? t / len : any_perpendicular(nn);
    const float w = glm::dot(glm::cross(nn, t), bit[i]) < 0.0f ? -1.0f : 1.0f;
    p.tangents[i] = glm::vec4(t, w);
  }
}

}  // namespace brume::scene

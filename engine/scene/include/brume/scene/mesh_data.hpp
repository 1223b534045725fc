// MeshData: triangle meshes as flat arrays ready for upload (one vertex layout, 32-bit indices).
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::scene {

struct Primitive {
  std::vector<glm::vec3> positions;  // metres, object space
  std::vector<glm::vec3> normals;    // unit; same count as positions
  std::vector<glm::vec4> tangents;   // xyz unit, w = bitangent sign; empty or same count
  std::vector<glm::vec2> uvs;        // TEXCOORD_0; empty or same count
  std::vector<std::uint32_t> indices;  // triangle list, 3 per triangle
  std::int32_t material = -1;          // index into SceneData::materials, -1 = default material

  [[nodiscard]] std::size_t triangle_count() const { return indices.size() / 3; }
};

struct MeshData {
  std::string name;
  std::vector<Primitive> primitives;
};

// Attribute counts agree, indices are a multiple of 3 and in range, positions/normals finite.
[[nodiscard]] Status validate(const Primitive& p);

}  // namespace brume::scene

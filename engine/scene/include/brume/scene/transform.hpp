// Transform: a node's local translation/rotation/scale (metres), the glTF TRS convention.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::scene {

struct Transform {
  glm::vec3 translation_m{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit quaternion (w, x, y, z)
  glm::vec3 scale{1.0f};
};

// T * R * S, the order glTF composes a node's matrix in.
[[nodiscard]] glm::mat4 to_matrix(const Transform& t);

// Finite translation and scale, non-zero scale, rotation of unit length (within 1e-3).
[[nodiscard]] Status validate(const Transform& t);

}  // namespace brume::scene

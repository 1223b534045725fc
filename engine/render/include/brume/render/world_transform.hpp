// WorldTransform: a node's object-to-world matrix, written by the transform system, read by extract.
#pragma once

#include <glm/mat4x4.hpp>

#include "brume/ecs/entity.hpp"

namespace brume::render {

struct WorldTransform {
  glm::mat4 matrix{1.0f};
};

// Optional: the entity whose world matrix this entity's Transform is relative to.
struct Parent {
  ecs::Entity entity;
};

}  // namespace brume::render

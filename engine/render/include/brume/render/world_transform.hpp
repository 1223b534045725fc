// WorldTransform: a node's object-to-world matrix, written by update_world_transforms, read by extract.
#pragma once

#include <glm/mat4x4.hpp>

namespace brume::render {

struct WorldTransform {
  glm::mat4 matrix{1.0f};
};

}  // namespace brume::render

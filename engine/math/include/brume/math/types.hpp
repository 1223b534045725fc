// GLM vector types under Brume's names, so engine code says math::Vec3 and the GLM choice stays in one place.
#pragma once

#include <glm/glm.hpp>

namespace brume::math {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using DVec2 = glm::dvec2;
using DVec3 = glm::dvec3;
using DVec4 = glm::dvec4;

}  // namespace brume::math

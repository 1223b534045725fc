// fmt_vec: prints glm vectors in error messages as "(x, y, z)".
#pragma once

#include <fmt/format.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>

namespace brume::scene {

inline std::string fmt_vec(glm::vec2 v) { return fmt::format("({}, {})", v.x, v.y); }
inline std::string fmt_vec(glm::vec3 v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }
inline std::string fmt_vec(glm::vec4 v) { return fmt::format("({}, {}, {}, {})", v.x, v.y, v.z, v.w); }

}  // namespace brume::scene

// Exposes the build-time embedded GLSL (the generated header is private to this target).
#include "brume/airlight/airlight_shader_sources.hpp"

#include "brume/airlight/airlight_shaders.hpp"

namespace brume::airlight {

std::string_view airlight_eval_compute_source() { return shaders::airlight_eval_comp; }

}  // namespace brume::airlight

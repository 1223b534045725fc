// The per-draw uniform block of the G-buffer pass (both stages read it).
#include "shader_bindings.h"

layout(std140, binding = BRUME_UBO_DRAW) uniform DrawBlock {
  mat4 u_model;
  mat4 u_normal_matrix;
  vec4 u_kd;
  vec4 u_ks_n;
  vec4 u_emission;  // rgb emitted radiance, w = surface id (gbuffer_surface.glsl)
};

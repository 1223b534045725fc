// The blocks of sslpv-rsm (mirrors: RsmFaceBlock, RsmDrawBlock in sslpv_blocks.hpp).
#include "shader_bindings.h"
layout(std140, binding = BRUME_UBO_PASS) uniform RsmFaceBlock {
  mat4 u_face_view_proj;
  vec4 u_light;      // xyz position (point, spot) or travel direction (directional); w SSLPV_LIGHT_*
  vec4 u_intensity;  // rgb W/sr or W/m^2; w range m (0 = unbounded)
  vec4 u_spot;       // xyz cone axis, w cos_outer
  vec4 u_frame;      // x cos_inner, y tan(half fov) or texel area m^2, z texels per side
};
layout(std140, binding = BRUME_UBO_DRAW) uniform RsmDrawBlock {
  mat4 u_model;
  mat4 u_normal_matrix;
  vec4 u_draw_params;  // x 1 translucent / 0 opaque, y eta
};

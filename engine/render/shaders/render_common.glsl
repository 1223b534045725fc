// Core uniform blocks and helpers shared by the core passes and the modules' deferred passes.
#include "shader_bindings.h"

layout(std140, binding = BRUME_UBO_CAMERA) uniform CameraBlock {
  mat4 u_view_proj;
  mat4 u_inv_view_proj;
  vec4 u_camera_pos;
  vec4 u_viewport;  // width, height, near, far
};

// World position of a pixel from its window depth in [0, 1] (GL's default depth range).
vec3 brume_world_from_depth(vec2 uv, float depth) {
  vec4 ndc = vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  vec4 w = u_inv_view_proj * ndc;
  return w.xyz / w.w;
}

// Direction of the view ray through a pixel (from the camera, unit length).
vec3 brume_view_dir(vec2 uv) {
  return normalize(brume_world_from_depth(uv, 1.0) - u_camera_pos.xyz);
}

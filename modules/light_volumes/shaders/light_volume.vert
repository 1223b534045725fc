#version 450 core
// light-volumes-accumulate, vertex stage: vertex gl_VertexID of one face's light-volume mesh, built
// from the shadow map with no vertex buffer (lv_node; an index buffer names each triangle's three
// nodes, so each node is shaded once, not once per triangle corner): a grid node displaced along its texel's
// light ray to the stored depth (texelFetch of the face's tile), its copy on the near plane
// (orthographic faces), or the apex (perspective faces: the matrix's centre of projection).
// CPU twin: light_volume_vertex_kernel.
#include "render_common.glsl"
#include "light_volume_block.glsl"

layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler2DArray t_shadow_depth;  // window depth, nearest

layout(location = 0) out vec4 v_world;

// The depth-tested draw's push toward the eye: kDepthTestPush, pushed_clip_z().
float lv_pushed_clip_z(vec3 eye, vec3 p) {
  const float k = 1.0 + LV_DEPTH_TEST_PUSH;
  return (u_view_proj * vec4(eye + (p - eye) / k, 1.0)).z * k;
}

void main() {
  if (u_grid.z == 0) {
    // The face's eye or scene term: the core's full-screen triangle, at window depth 0 (clamped)
    // so that the depth test keeps every pixel.
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    v_world = vec4(u_camera_pos.xyz, 1.0);
    gl_Position = vec4(p, -1.0, 1.0);
    return;
  }
  ivec3 c = u_march.z > 0.5 ? lv_corner(gl_VertexID, u_grid.z, u_grid.w != 0, u_intensity.w > 0.5)
                            : lv_node(gl_VertexID, u_grid.z, u_grid.w != 0);
  vec4 w;
  if (c.z == 2) {
    w = u_face_inv_view_proj * vec4(0.0, 0.0, 1.0, 0.0);
  } else {
    ivec2 texel = ivec2(lv_node_texel(c.x), lv_node_texel(c.y));
    float depth = c.z == 0 ? texelFetch(t_shadow_depth, ivec3(u_tile.xy + texel, u_tile.z), 0).r : 0.0;
    vec2 uv = (vec2(texel) + 0.5) / float(u_grid.x);
    w = u_face_inv_view_proj * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  }
  vec3 world = w.xyz / w.w;
  v_world = vec4(world, 1.0);
  vec4 clip = u_view_proj * vec4(world, 1.0);
  gl_Position = vec4(clip.xy, lv_pushed_clip_z(u_camera_pos.xyz, world), clip.w);
}

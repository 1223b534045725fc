#version 450 core
// light-volumes.debug = wireframe, fragment stage: the edges of every face's light-volume mesh
// (light_volume.vert's vertices, drawn with line polygons) in one colour per light type, written
// over the in-scatter target far above any radiance the tone map shows unclipped, so the edges read
// as saturated lines over the frame: directional yellow, spot cyan, point magenta. No CPU twin: the
// null device rasterises no lines.
#include "light_volume_block.glsl"

layout(location = 0) in vec4 v_world;
layout(location = 0) out vec4 o_color;

void main() {
  vec3 hue = u_light.w > 0.5 ? vec3(1.0, 0.85, 0.0) : u_cone.w >= -1.0 ? vec3(0.0, 0.9, 1.0) : vec3(1.0, 0.0, 0.9);
  o_color = vec4(hue * 1.0e6, 0.0);
}

// What the light-volume passes read: the per-face block (mirrored in C++ by
// light_volumes::LightVolumeDrawBlock, size pinned by a static_assert), the vertex-id layout of a
// face's indexed draw and the spot cone along a ray (twins of light_volume_draw.hpp / .cpp).
#include "shader_bindings.h"

layout(std140, binding = BRUME_UBO_PASS) uniform LightVolumeBlock {
  mat4 u_face_inv_view_proj;  // the face's clip space -> world
  vec4 u_light;               // xyz position (point, spot) or unit travel direction; w 1 = directional
  vec4 u_intensity;           // rgb I0 (W/sr) or E0 (W/m^2); w 1 = swap two corners of every triangle
  vec4 u_kt;                  // rgb extinction (1/m); w HG g
  vec4 u_albedo;              // rgb sigma_s / kappa_t; w 1 = grey
  vec4 u_cone;                // xyz spot axis; w cos outer half-angle, < -1 = no cone
  vec4 u_entry;               // directional: a point of the entry plane
  vec4 u_slab;                // directional cascade: view-depth slab [x, y] (m); y <= 0: none
  vec4 u_forward;             // xyz camera forward axis
  vec4 u_eye_face;            // the eye: xy texel units, z window depth; w 1 = in front of the face
  ivec4 u_grid;               // x r, y step, z nodes per side (0: the face's eye term), w 1 = orthographic
  ivec4 u_tile;               // xy first texel of the face, z layer, w vertices
  mat4 u_face_view_proj;      // the face's world -> clip space (the ray march's visibility)
  vec4 u_march;               // ray march: x samples per face draw, y the longest ray in the face (m); z 1 = non-indexed face draw; w 1 = scene term
};

int lv_node_texel(int i) { return min(i * u_grid.y, u_grid.x - 1); }

void lv_boundary_edge(int e, int nodes, out ivec2 n0, out ivec2 n1) {
  int cells = nodes - 1;
  int side = e / cells;
  int s = e % cells;
  int last = nodes - 1;
  if (side == 0) {
    n0 = ivec2(s, 0); n1 = ivec2(s + 1, 0);
  } else if (side == 1) {
    n0 = ivec2(last, s); n1 = ivec2(last, s + 1);
  } else if (side == 2) {
    n0 = ivec2(last - s, last); n1 = ivec2(last - s - 1, last);
  } else {
    n0 = ivec2(0, last - s); n1 = ivec2(0, last - s - 1);
  }
}

// Grid node and kind (0 surface, 1 near plane, 2 apex) of vertex `id` of the indexed draw:
// light_volume_node(). The triangles' corners are the index buffer's (light_volume_indices()).
ivec3 lv_node(int id, int nodes, bool ortho) {
  int surface = nodes * nodes;
  if (id < surface) return ivec3(id % nodes, id / nodes, 0);
  if (!ortho) return ivec3(0, 0, 2);
  ivec2 n0, n1;
  lv_boundary_edge(id - surface, nodes, n0, n1);
  return ivec3(n0, 1);
}

// Grid node and kind of vertex `id` of the non-indexed draw (march.z = 1, a benchmark's baseline):
// light_volume_corner().
ivec3 lv_corner(int id, int nodes, bool ortho, bool flip) {
  int cells = nodes - 1;
  int corner = id % 3;
  if (flip && corner != 0) corner = 3 - corner;
  int surface = 6 * cells * cells;
  if (id < surface) {
    const int di[6] = int[6](0, 1, 1, 0, 1, 0);
    const int dj[6] = int[6](0, 0, 1, 0, 1, 1);
    int q = id / 6;
    int c = (id % 6) / 3 * 3 + corner;
    return ivec3(q % cells + di[c], q / cells + dj[c], 0);
  }
  int rest = id - surface;
  ivec2 n0, n1;
  if (!ortho) {
    lv_boundary_edge(rest / 3, nodes, n0, n1);
    if (corner == 0) return ivec3(n1, 0);
    if (corner == 1) return ivec3(n0, 0);
    return ivec3(0, 0, 2);
  }
  int sides = 4 * cells * 6;
  if (rest < sides) {
    lv_boundary_edge(rest / 6, nodes, n0, n1);
    int c = (rest % 6) / 3 * 3 + corner;
    if (c == 0 || c == 3) return ivec3(n1, 0);
    if (c == 1) return ivec3(n0, 0);
    if (c == 2 || c == 4) return ivec3(n0, 1);
    return ivec3(n1, 1);
  }
  const int ci[6] = int[6](0, 0, 1, 0, 1, 1);
  const int cj[6] = int[6](0, 1, 1, 0, 1, 0);
  int last = nodes - 1;
  int c = (rest - sides) / 3 * 3 + corner;
  return ivec3(ci[c] * last, cj[c] * last, 1);
}

// Whether a point (in the face's coordinates, as u_eye_face holds the eye's) lies inside the
// face's volume by the mesh's surface there: point_inside_face().
bool lv_point_inside(sampler2DArray depth_map, vec4 at) {
  int r = u_grid.x;
  int step = u_grid.y;
  int nodes = (r - 1 + step - 1) / step + 1;
  if (at.w < 0.5) return false;
  float px = at.x - 0.5;
  float py = at.y - 0.5;
  float z = at.z;
  float last = float(r - 1);
  if (!(px >= 0.0 && py >= 0.0 && px <= last && py <= last)) return false;
  if (u_grid.w != 0 && z < 0.0) return false;
  int ci = min(int(px) / step, nodes - 2);
  int cj = min(int(py) / step, nodes - 2);
  int x0 = lv_node_texel(ci);
  int x1 = lv_node_texel(ci + 1);
  int y0 = lv_node_texel(cj);
  int y1 = lv_node_texel(cj + 1);
  float fx = (px - float(x0)) / float(x1 - x0);
  float fy = (py - float(y0)) / float(y1 - y0);
  float d00 = texelFetch(depth_map, ivec3(u_tile.xy + ivec2(x0, y0), u_tile.z), 0).r;
  float d10 = texelFetch(depth_map, ivec3(u_tile.xy + ivec2(x1, y0), u_tile.z), 0).r;
  float d01 = texelFetch(depth_map, ivec3(u_tile.xy + ivec2(x0, y1), u_tile.z), 0).r;
  float d11 = texelFetch(depth_map, ivec3(u_tile.xy + ivec2(x1, y1), u_tile.z), 0).r;
  float depth = fx >= fy ? d00 + fx * (d10 - d00) + fy * (d11 - d10) : d00 + fy * (d01 - d00) + fx * (d11 - d01);
  return z <= depth;
}

// The eye inside the face's volume: eye_inside_face().
bool lv_eye_inside(sampler2DArray depth_map) { return lv_point_inside(depth_map, u_eye_face); }

const float LV_DEPTH_TEST_PUSH = 1.0 / 512.0;  // kDepthTestPush

// A world point in the face's coordinates: face_coordinates().
vec4 lv_face_coordinates(vec3 p) {
  vec4 clip = u_face_view_proj * vec4(p, 1.0);
  vec3 ndc = clip.xyz / clip.w;
  float rf = float(u_grid.x);
  return vec4((ndc.xy * 0.5 + 0.5) * rf, ndc.z * 0.5 + 0.5, u_grid.w != 0 || clip.w > 0.0 ? 1.0 : 0.0);
}

// [c0, c1] of eye + x dir inside the forward nappe of the spot cone: spot_cone_interval().
bool lv_cone_interval(vec3 eye, vec3 dir, vec3 apex, vec3 axis, float cos_outer, out float c0, out float c1) {
  vec3 o = eye - apex;
  float dv = dot(dir, axis);
  float ov = dot(o, axis);
  float cc = cos_outer * cos_outer;
  float qa = dv * dv - cc;
  float qb = 2.0 * (dv * ov - cc * dot(dir, o));
  float qc = ov * ov - cc * dot(o, o);
  float inf = uintBitsToFloat(0x7f800000u);
  // 0, the roots, the apex plane (p.v = 0), infinity: sorted as they are added.
  float cand[3] = float[3](-1.0, -1.0, -1.0);
  float disc = qb * qb - 4.0 * qa * qc;
  if (qa != 0.0 && disc >= 0.0) {
    float q = -0.5 * (qb + (qb >= 0.0 ? 1.0 : -1.0) * sqrt(disc));
    cand[0] = q / qa;
    if (q != 0.0) cand[1] = qc / q;
  } else if (qa == 0.0 && qb != 0.0) {
    cand[0] = -qc / qb;
  }
  if (dv != 0.0) cand[2] = -ov / dv;
  float cuts[5] = float[5](0.0, 0.0, 0.0, 0.0, 0.0);
  int n = 1;
  for (int m = 0; m < 3; ++m) {
    float r = cand[m];
    if (!(r > 0.0) || isinf(r)) continue;
    int k = n++;
    for (; k > 1 && cuts[k - 1] > r; --k) cuts[k] = cuts[k - 1];
    cuts[k] = r;
  }
  cuts[n] = inf;
  bool found = false;
  c0 = 0.0;
  c1 = 0.0;
  for (int k = 0; k < n; ++k) {
    float a = cuts[k];
    float b = cuts[k + 1];
    float mid = isinf(b) ? 2.0 * a + 1.0 : 0.5 * (a + b);
    vec3 p = o + mid * dir;
    float pv = dot(p, axis);
    if (!(pv >= 0.0 && pv * pv >= cc * dot(p, p))) continue;
    if (!found) c0 = a;
    c1 = b;
    found = true;
  }
  return found;
}

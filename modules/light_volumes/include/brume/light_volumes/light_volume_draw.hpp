// One light-volume draw as the GPU builds it: the per-face uniform block, the grid a vertex id names, the spot cone along a ray.
//
// A face's mesh has no vertex buffer: vertex `id` of the (non-indexed) draw is a corner of one triangle of the
// grid over the shadow-map tile (nodes every `step` texels, the last node on the last texel),
// displaced to the stored depth, or of the side faces that close it (to the apex for a
// perspective face; to the near plane, plus the near cap, for an orthographic one). The triangle
// order and winding are build_light_volume_mesh's (light_volume_mesh.hpp), so at step 1 the GPU
// mesh is the CPU reference's mesh; `flip` swaps two corners of every triangle (the face matrix's
// handedness decides it, as the CPU mesh's signed volume does). light_volume_block.glsl is the
// GLSL twin of light_volume_corner and spot_cone_interval; the CPU kernels call these.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <limits>
#include <utility>
#include <vector>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace brume::light_volumes {

// Mirror of LightVolumeBlock in light_volume_block.glsl (std140).
struct LightVolumeDrawBlock {
  glm::mat4 inv_view_proj{1.0f};  // the face's clip space -> world
  glm::vec4 light{0.0f};          // xyz: position (point, spot) or unit travel direction (directional); w: 1 = directional
  glm::vec4 intensity{0.0f};      // rgb: I0 (W/sr) or E0 (W/m²); w: 1 = swap two corners of every triangle
  glm::vec4 kt{0.0f};             // rgb: extinction (1/m); w: HG g
  glm::vec4 albedo{1.0f};         // rgb: sigma_s / kappa_t; w: 1 = grey (one channel serves all three)
  glm::vec4 cone{0.0f, 0.0f, -1.0f, -2.0f};  // xyz: spot axis (unit); w: cos of the outer half-angle, < -1 = no cone
  glm::vec4 entry{0.0f};          // directional: xyz a point of the plane where the light enters the medium
  // Directional cascades: the view-depth slab [x, y] (m along `forward`) the cascade covers; y <= 0: no slab.
  glm::vec4 slab{0.0f};
  glm::vec4 forward{0.0f, 0.0f, -1.0f, 0.0f};  // xyz: the camera's unit forward axis
  // The eye in the face's coordinates: xy texel units (centres at i + 0.5), z window depth; w: 1 when
  // the eye is in front of a perspective face (clip w > 0) or always for an orthographic one.
  glm::vec4 eye_face{0.0f};
  glm::ivec4 grid{0};             // x: r texels per side, y: step (texels per grid cell), z: nodes per side, w: 1 = orthographic
  // xy: the face's first texel in the array layer, z: layer, w: vertices of the draw. A draw of 3
  // vertices with grid.z = 0 is the face's eye term instead (a full-screen triangle, see below).
  glm::ivec4 tile{0};
  glm::mat4 view_proj{1.0f};  // the face's world -> clip space (the ray march's visibility test)
  // The ray march (light-volumes-raymarch): x samples per face draw, y the ray length (m) past
  // which no point lies in the face's frustum (the march's end where the pixel shows sky).
  // z: 1 = the face is drawn without its index buffer (light_volume_corner's vertex ids).
  // w: 1 = with grid.z = 0, the face's scene term of the depth-tested draw (kDepthTestPush) instead of its eye term.
  glm::vec4 march{0.0f};
};
static_assert(sizeof(LightVolumeDrawBlock) == 320, "LightVolumeDrawBlock must match std140 LightVolumeBlock");

// The clamp a face's F applies along a ray (the spot cone, the cascade's slab), and the eye term it
// makes necessary: with G(x) = F(clamp(x, lo, hi)) the faces sum to the lit integral over [lo, hi]
// plus inside(eye) G(0), so a face whose volume holds the eye with lo > 0 draws a full-screen
// −F(lo) (the draw with grid.z = 0). The eye's inside test reads the mesh's own surface at the eye:
// eye_inside_face below (GLSL lv_eye_inside).

enum class CornerKind : std::uint8_t { surface = 0, near_plane = 1, apex = 2 };

struct LightVolumeCorner {
  int i = 0, j = 0;  // grid node (0 .. nodes - 1)
  CornerKind kind = CornerKind::surface;
};

// Grid nodes per side for r texels at `step` texels per cell (the last node on texel r - 1).
[[nodiscard]] int grid_nodes(int resolution, int step);
// Texel of node i.
[[nodiscard]] int node_texel(int i, int resolution, int step);
// Vertices of one face's draw: 6 (n-1)^2 surface, then 3 per boundary edge (perspective) or 6 per
// boundary edge and 6 for the near cap (orthographic).
[[nodiscard]] int light_volume_vertex_count(int nodes, bool orthographic);
[[nodiscard]] LightVolumeCorner light_volume_corner(int vertex_id, int nodes, bool orthographic, bool flip);

// The indexed form of the same draw: one vertex per node that a triangle uses, so the vertex stage
// runs once per node rather than once per triangle corner (six times per surface node). Vertex ids:
// surface node (i, j) is j * nodes + i; then the near-plane copies of the boundary nodes in the
// boundary edges' order (orthographic), or the apex (perspective). Index k of
// light_volume_indices names the vertex of light_volume_corner(k, ...), so the triangles, their
// order and winding are the non-indexed draw's.
[[nodiscard]] int light_volume_node_count(int nodes, bool orthographic);
[[nodiscard]] int light_volume_node_id(const LightVolumeCorner& c, int nodes);
[[nodiscard]] LightVolumeCorner light_volume_node(int node_id, int nodes, bool orthographic);
[[nodiscard]] std::vector<std::uint32_t> light_volume_indices(int nodes, bool orthographic, bool flip);

// Whether a face's light volume can put a fragment on the screen: false when the hull of its
// frustum (the apex and the far square of a perspective face, the box of an orthographic one), which
// holds every vertex of its mesh, lies wholly outside one side plane of the camera's view pyramid
// (|x| <= w, |y| <= w in clip space). The near and far planes do not cull: the pass clamps depth
// instead of clipping there. Conservative: a face it keeps may still draw nothing.
[[nodiscard]] bool face_volume_reaches_view(const glm::mat4& face_inv_view_proj, bool orthographic,
                                            const glm::mat4& camera_view_proj);

// Whether a point lies inside the face's light volume, by the mesh's surface: the depth
// interpolated over the grid triangle above the point (planar in window coordinates), `fetch`
// reading texel (x, y) of the face's tile. `at` is the point in the face's coordinates as
// block.eye_face holds the eye's (face_coordinates).
template <class Fetch>
bool point_inside_face(const LightVolumeDrawBlock& blk, const glm::vec4& at, Fetch fetch) {
  const int r = blk.grid.x, step = blk.grid.y, nodes = grid_nodes(r, step);
  if (at.w < 0.5f) return false;
  const float px = at.x - 0.5f, py = at.y - 0.5f, z = at.z;
  const auto last = static_cast<float>(r - 1);
  if (!(px >= 0.0f && py >= 0.0f && px <= last && py <= last)) return false;
  if (blk.grid.w != 0 && z < 0.0f) return false;  // the light side of an orthographic face's near cap
  const int ci = std::min(static_cast<int>(px) / step, nodes - 2), cj = std::min(static_cast<int>(py) / step, nodes - 2);
  const int x0 = node_texel(ci, r, step), x1 = node_texel(ci + 1, r, step);
  const int y0 = node_texel(cj, r, step), y1 = node_texel(cj + 1, r, step);
  const float fx = (px - static_cast<float>(x0)) / static_cast<float>(x1 - x0);
  const float fy = (py - static_cast<float>(y0)) / static_cast<float>(y1 - y0);
  const float d00 = fetch(x0, y0), d10 = fetch(x1, y0), d01 = fetch(x0, y1), d11 = fetch(x1, y1);
  // {v00, v10, v11} below the diagonal, {v00, v11, v01} above it.
  const float depth = fx >= fy ? d00 + fx * (d10 - d00) + fy * (d11 - d10) : d00 + fy * (d01 - d00) + fx * (d11 - d01);
  return z <= depth;
}

// Whether the eye (block.eye_face) lies inside the face's light volume (point_inside_face).
template <class Fetch>
bool eye_inside_face(const LightVolumeDrawBlock& blk, Fetch fetch) {
  return point_inside_face(blk, blk.eye_face, fetch);
}

// A world point in a face's coordinates: xy texel units (centres at i + 0.5), z window depth, w 1
// where the point lies in front of a perspective face (clip w > 0) or always for an orthographic
// one. GLSL lv_face_coordinates.
[[nodiscard]] inline glm::vec4 face_coordinates(const glm::mat4& face_view_proj, int resolution, bool orthographic,
                                                const glm::vec3& p) {
  const glm::vec4 clip = face_view_proj * glm::vec4(p, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  const auto rf = static_cast<float>(resolution);
  return {(ndc.x * 0.5f + 0.5f) * rf, (ndc.y * 0.5f + 0.5f) * rf, ndc.z * 0.5f + 0.5f,
          orthographic || clip.w > 0.0f ? 1.0f : 0.0f};
}

// The depth-tested accumulate. Faces are depth-tested (less_equal, no writes) against the scene
// depth at their eye distance shrunk by 1 + kDepthTestPush, so a face crossing at t survives where
// t <= d (1 + kDepthTestPush), d the pixel's scene distance; a face lying on a lit surface is kept.
// For a closed volume the culled crossings, all beyond d (1 + kDepthTestPush) and each clamped to
// G(d), sum to G(d) n, n = 1 where that point lies inside the volume: one full-screen draw per face
// (the scene term, march.w = 1) adds it. A crossing at t in (d, d (1 + push)] is drawn (clamped to
// d) and lies before the tested point, so every crossing is counted once whatever the push; the
// push only has to exceed the depth buffer's resolution of the face against the surface. 2^-9 is
// exact in float.
inline constexpr float kDepthTestPush = 1.0f / 512.0f;

// Clip z of a face vertex for the depth-tested draw: the clip z of the point eye + (p - eye) / (1 +
// push) times (1 + push), with x, y, w unchanged. Window depth is then that of the point nearer
// the eye along the same pixel ray, and clip z stays affine in p (exact interpolation). GLSL
// lv_pushed_clip_z.
[[nodiscard]] inline float pushed_clip_z(const glm::mat4& camera_view_proj, const glm::vec3& eye, const glm::vec3& p) {
  constexpr float k = 1.0f + kDepthTestPush;
  const glm::vec4 c = camera_view_proj * glm::vec4(eye + (p - eye) / k, 1.0f);
  return c.z * k;
}

// The stretch [c0, c1] of the ray eye + x dir (x >= 0, dir unit) inside the forward nappe of the
// cone with apex `apex`, unit axis and cos of its half-angle (in [0, 1)); c1 may be +inf. Returns
// false when the ray misses it. The nappe is convex, so the inside part of a ray is one interval;
// the quadratic's roots split the ray and the middle of each piece decides which is inside.
template <class Vec3, class Real>
bool spot_cone_interval(Vec3 eye, Vec3 dir, Vec3 apex, Vec3 axis, Real cos_outer, Real& c0, Real& c1) {
  const Vec3 o = eye - apex;
  const Real dv = glm::dot(dir, axis), ov = glm::dot(o, axis), cc = cos_outer * cos_outer;
  // f(x) = ((p.v)^2 - c^2 |p|^2) with p = o + x dir: inside where f >= 0 and p.v >= 0.
  const Real qa = dv * dv - cc, qb = Real(2) * (dv * ov - cc * glm::dot(dir, o)), qc = ov * ov - cc * glm::dot(o, o);
  // Cuts: 0, the quadratic's roots, the apex plane (p.v = 0, where the nappe and its mirror meet:
  // the only cut a half-angle of 90 degrees has, whose double root rounding may lose), infinity.
  Real cuts[5] = {Real(0), Real(0), Real(0), Real(0), Real(0)};
  int n = 1;
  auto cut = [&](Real r) {
    if (!(r > Real(0)) || std::isinf(r)) return;
    int k = n++;
    for (; k > 1 && cuts[k - 1] > r; --k) cuts[k] = cuts[k - 1];
    cuts[k] = r;
  };
  const Real disc = qb * qb - Real(4) * qa * qc;
  if (qa != Real(0) && disc >= Real(0)) {
    // The stable pair of roots (no difference of nearly equal terms).
    const Real q = Real(-0.5) * (qb + std::copysign(std::sqrt(disc), qb));
    cut(q / qa);
    if (q != Real(0)) cut(qc / q);
  } else if (qa == Real(0) && qb != Real(0)) {
    cut(-qc / qb);
  }
  if (dv != Real(0)) cut(-ov / dv);
  cuts[n] = std::numeric_limits<Real>::infinity();
  bool found = false;
  for (int k = 0; k < n; ++k) {
    const Real a = cuts[k], b = cuts[k + 1];
    const Real mid = std::isinf(b) ? Real(2) * a + Real(1) : Real(0.5) * (a + b);
    const Vec3 p = o + mid * dir;
    const Real pv = glm::dot(p, axis);
    if (!(pv >= Real(0) && pv * pv >= cc * glm::dot(p, p))) continue;
    if (!found) c0 = a;
    c1 = b;
    found = true;
  }
  return found;
}

}  // namespace brume::light_volumes

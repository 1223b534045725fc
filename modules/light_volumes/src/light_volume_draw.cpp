// The vertex-id layout of a light-volume draw (the CPU twin of light_volume_block.glsl), its index buffer, the face culling.
#include "brume/light_volumes/light_volume_draw.hpp"

#include <algorithm>
#include <glm/vec3.hpp>

namespace brume::light_volumes {

int grid_nodes(int resolution, int step) { return (resolution - 1 + step - 1) / step + 1; }

int node_texel(int i, int resolution, int step) { return std::min(i * step, resolution - 1); }

int light_volume_vertex_count(int nodes, bool orthographic) {
  const int cells = nodes - 1;
  return 6 * cells * cells + (orthographic ? 4 * cells * 6 + 6 : 4 * cells * 3);
}

namespace {

// Boundary edge e (counter-clockwise in (u, v): bottom, right, top, left), its two nodes.
void boundary_edge(int e, int nodes, int& i0, int& j0, int& i1, int& j1) {
  const int cells = nodes - 1, side = e / cells, s = e % cells, last = nodes - 1;
  switch (side) {
    case 0: i0 = s, j0 = 0, i1 = s + 1, j1 = 0; break;
    case 1: i0 = last, j0 = s, i1 = last, j1 = s + 1; break;
    case 2: i0 = last - s, j0 = last, i1 = last - s - 1, j1 = last; break;
    default: i0 = 0, j0 = last - s, i1 = 0, j1 = last - s - 1; break;
  }
}

}  // namespace

LightVolumeCorner light_volume_corner(int vertex_id, int nodes, bool orthographic, bool flip) {
  const int cells = nodes - 1;
  int corner = vertex_id % 3;
  if (flip && corner != 0) corner = 3 - corner;
  const int surface = 6 * cells * cells;
  if (vertex_id < surface) {
    // {v00, v10, v11}, {v00, v11, v01}
    constexpr int di[6] = {0, 1, 1, 0, 1, 0}, dj[6] = {0, 0, 1, 0, 1, 1};
    const int q = vertex_id / 6, c = (vertex_id % 6) / 3 * 3 + corner;
    return {q % cells + di[c], q / cells + dj[c], CornerKind::surface};
  }
  const int rest = vertex_id - surface;
  if (!orthographic) {
    // {e1, e0, apex}
    int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
    boundary_edge(rest / 3, nodes, i0, j0, i1, j1);
    if (corner == 0) return {i1, j1, CornerKind::surface};
    if (corner == 1) return {i0, j0, CornerKind::surface};
    return {0, 0, CornerKind::apex};
  }
  const int sides = 4 * cells * 6;
  if (rest < sides) {
    // {e1, e0, near(e0)}, {e1, near(e0), near(e1)}
    int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
    boundary_edge(rest / 6, nodes, i0, j0, i1, j1);
    const int c = (rest % 6) / 3 * 3 + corner;
    switch (c) {
      case 0: case 3: return {i1, j1, CornerKind::surface};
      case 1: return {i0, j0, CornerKind::surface};
      case 2: case 4: return {i0, j0, CornerKind::near_plane};
      default: return {i1, j1, CornerKind::near_plane};
    }
  }
  // Near cap {c00, c01, c11}, {c00, c11, c10}.
  const int last = nodes - 1;
  constexpr int ci[6] = {0, 0, 1, 0, 1, 1}, cj[6] = {0, 1, 1, 0, 1, 0};
  const int c = (rest - sides) / 3 * 3 + corner;
  return {ci[c] * last, cj[c] * last, CornerKind::near_plane};
}

bool face_volume_reaches_view(const glm::mat4& face_inv_view_proj, bool orthographic, const glm::mat4& camera_view_proj) {
  glm::vec4 hull[8];
  int n = 0;
  for (int k = 0; k < 8; ++k) {
    const bool near_corner = (k & 4) == 0;
    if (!orthographic && near_corner) continue;  // the apex replaces the near square
    hull[n++] = face_inv_view_proj * glm::vec4(k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, near_corner ? -1.0f : 1.0f, 1.0f);
  }
  if (!orthographic) hull[n++] = face_inv_view_proj * glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);  // the shader's apex
  // Each plane of the pyramid: x + w >= 0, w - x >= 0, y + w >= 0, w - y >= 0.
  bool outside[4] = {true, true, true, true};
  for (int k = 0; k < n; ++k) {
    const glm::vec4 c = camera_view_proj * glm::vec4(glm::vec3(hull[k]) / hull[k].w, 1.0f);
    outside[0] = outside[0] && c.x + c.w < 0.0f;
    outside[1] = outside[1] && c.w - c.x < 0.0f;
    outside[2] = outside[2] && c.y + c.w < 0.0f;
    outside[3] = outside[3] && c.w - c.y < 0.0f;
  }
  return !(outside[0] || outside[1] || outside[2] || outside[3]);
}

int light_volume_node_count(int nodes, bool orthographic) {
  return nodes * nodes + (orthographic ? 4 * (nodes - 1) : 1);
}

int light_volume_node_id(const LightVolumeCorner& c, int nodes) {
  if (c.kind == CornerKind::surface) return c.j * nodes + c.i;
  if (c.kind == CornerKind::apex) return nodes * nodes;
  // The boundary position of (i, j), inverse of boundary_edge's first node.
  const int cells = nodes - 1, last = nodes - 1;
  int p = 0;
  if (c.j == 0 && c.i < last) p = c.i;
  else if (c.i == last && c.j < last) p = cells + c.j;
  else if (c.j == last && c.i > 0) p = 2 * cells + (last - c.i);
  else p = 3 * cells + (last - c.j);
  return nodes * nodes + p;
}

LightVolumeCorner light_volume_node(int node_id, int nodes, bool orthographic) {
  const int surface = nodes * nodes;
  if (node_id < surface) return {node_id % nodes, node_id / nodes, CornerKind::surface};
  if (!orthographic) return {0, 0, CornerKind::apex};
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0;
  boundary_edge(node_id - surface, nodes, i0, j0, i1, j1);
  return {i0, j0, CornerKind::near_plane};
}

std::vector<std::uint32_t> light_volume_indices(int nodes, bool orthographic, bool flip) {
  const int n = light_volume_vertex_count(nodes, orthographic);
  std::vector<std::uint32_t> out(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    out[static_cast<std::size_t>(k)] =
        static_cast<std::uint32_t>(light_volume_node_id(light_volume_corner(k, nodes, orthographic, flip), nodes));
  return out;
}

}  // namespace brume::light_volumes

// The vertex-id layout of a light-volume draw (the CPU twin of light_volume_grid.glsl).
#include "brume/light_volumes/light_volume_draw.hpp"

#include <algorithm>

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

}  // namespace brume::light_volumes

// traverse_grid: the exact voxel-by-voxel walk of a ray through a CloudMedium's box (Amanatides & Woo).
//
// Every stage integrates piecewise-constant extinction, so walking whole voxel segments makes the
// optical depth along a ray exact up to rounding (no step-size error anywhere in the pipeline).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

#include "brume/clouds/cloud_medium.hpp"

namespace brume::clouds {

// The ray parameter interval [t0, t1] inside the box, clipped to [0, t_max]; false if it misses.
inline bool clip_to_box(const CloudMedium& m, const glm::dvec3& origin, const glm::dvec3& dir, double t_max,
                        double& t0, double& t1) {
  t0 = 0.0;
  t1 = t_max;
  const glm::dvec3 hi = m.origin_m + m.extent_m();
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0) {
      if (origin[a] < m.origin_m[a] || origin[a] > hi[a]) return false;
      continue;
    }
    double ta = (m.origin_m[a] - origin[a]) / dir[a];
    double tb = (hi[a] - origin[a]) / dir[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

// Calls visit(voxel_index, t_enter, t_exit) for each voxel the ray crosses inside the box, in order,
// for t in [0, t_max]; visit returns false to stop. dir is a unit vector, so t is in metres.
template <class Visit>
void traverse_grid(const CloudMedium& m, const glm::dvec3& origin, const glm::dvec3& dir, double t_max,
                   Visit&& visit) {
  double t = 0.0, t_end = 0.0;
  if (!clip_to_box(m, origin, dir, t_max, t, t_end)) return;
  // A point just past the entry, so a ray entering on a voxel edge starts in the voxel it enters.
  const glm::dvec3 entry = origin + dir * (t + 1e-7 * (t_end - t));
  std::int64_t cell[3];
  std::int64_t step[3];
  double t_plane[3];  // where the ray crosses the cell's next boundary along each axis
  const std::int64_t stride[3] = {1, static_cast<std::int64_t>(m.size[0]),
                                  static_cast<std::int64_t>(m.size[0]) * static_cast<std::int64_t>(m.size[1])};
  auto next_plane = [&](int a) {
    const double plane = m.origin_m[a] + static_cast<double>(cell[a] + (step[a] > 0 ? 1 : 0)) * m.spacing_m[a];
    return (plane - origin[a]) / dir[a];
  };
  for (int a = 0; a < 3; ++a) {
    const auto n = static_cast<std::int64_t>(m.size[static_cast<std::size_t>(a)]);
    const auto c = static_cast<std::int64_t>(std::floor((entry[a] - m.origin_m[a]) / m.spacing_m[a]));
    cell[a] = std::clamp<std::int64_t>(c, 0, n - 1);
    step[a] = dir[a] > 0.0 ? 1 : (dir[a] < 0.0 ? -1 : 0);
    t_plane[a] = step[a] == 0 ? std::numeric_limits<double>::infinity() : next_plane(a);
  }
  std::int64_t index = cell[0] + cell[1] * stride[1] + cell[2] * stride[2];
  for (;;) {
    // The first axis with the smallest crossing (ties: the lowest axis).
    int axis = 0;
    if (t_plane[1] < t_plane[axis]) axis = 1;
    if (t_plane[2] < t_plane[axis]) axis = 2;
    const double t_exit = std::min(std::max(t_plane[axis], t), t_end);
    if (!visit(static_cast<std::size_t>(index), t, t_exit)) return;
    if (t_exit >= t_end) return;
    t = t_exit;
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= static_cast<std::int64_t>(m.size[static_cast<std::size_t>(axis)])) return;
    index += step[axis] * stride[axis];
    t_plane[axis] = next_plane(axis);
  }
}

// Optical depth along the ray over [0, t_max] metres (dir a unit vector).
inline double optical_depth(const CloudMedium& m, const glm::dvec3& origin, const glm::dvec3& dir, double t_max) {
  double tau = 0.0;
  traverse_grid(m, origin, dir, t_max, [&](std::size_t v, double a, double b) {
    tau += static_cast<double>(m.extinction[v]) * (b - a);
    return true;
  });
  return tau;
}

}  // namespace brume::clouds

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
  for (int a = 0; a < 3; ++a) {
    const auto n = static_cast<std::int64_t>(m.size[static_cast<std::size_t>(a)]);
    const auto c = static_cast<std::int64_t>(std::floor((entry[a] - m.origin_m[a]) / m.spacing_m[a]));
    cell[a] = std::clamp<std::int64_t>(c, 0, n - 1);
    step[a] = dir[a] > 0.0 ? 1 : (dir[a] < 0.0 ? -1 : 0);
  }
  for (;;) {
    double t_next = std::numeric_limits<double>::infinity();
    int axis = 0;
    for (int a = 0; a < 3; ++a) {
      if (step[a] == 0) continue;
      const double plane = m.origin_m[a] + static_cast<double>(cell[a] + (step[a] > 0 ? 1 : 0)) * m.spacing_m[a];
      const double ta = (plane - origin[a]) / dir[a];
      if (ta < t_next) {
        t_next = ta;
        axis = a;
      }
    }
    const double t_exit = std::min(std::max(t_next, t), t_end);
    const std::size_t index = m.index(static_cast<std::uint32_t>(cell[0]), static_cast<std::uint32_t>(cell[1]),
                                      static_cast<std::uint32_t>(cell[2]));
    if (!visit(index, t, t_exit)) return;
    if (t_exit >= t_end) return;
    t = t_exit;
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= static_cast<std::int64_t>(m.size[static_cast<std::size_t>(axis)])) return;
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

// The ground-truth scene of brume-clouds-mc: a small cumulus, its sun, sky and camera, at two sizes.
//
// "small" is the committed comparison (32 x 24 x 18 voxels of 25 m, 80 x 60 pixels); "tiny"
// (12 x 9 x 7 voxels of 66.7 m, 20 x 15 pixels: the same cloud, coarser) is what CI runs. The
// density is a union of soft spheres (a smoothstep shell one voxel-width wide at 25 m) with a
// flat base, kappa = 0.04/m in the core: about 16 optical depths across.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_camera.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"

namespace brume::clouds::ground_truth {

struct Scene {
  CloudMedium medium;
  CloudLighting lighting;
  CloudCamera camera;
};

inline double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// size "small" or "tiny"; false for anything else.
inline bool make_scene(std::string_view size, Scene& out) {
  std::array<std::uint32_t, 3> n{};
  std::uint32_t w = 0, h = 0;
  if (size == "small") {
    n = {32, 24, 18};
    w = 80;
    h = 60;
  } else if (size == "tiny") {
    n = {12, 9, 7};
    w = 20;
    h = 15;
  } else {
    return false;
  }
  const glm::dvec3 extent(800.0, 600.0, 450.0);
  CloudMedium& m = out.medium;
  m.size = n;
  m.origin_m = {-400.0, 1000.0, -225.0};
  m.spacing_m = extent / glm::dvec3(n[0], n[1], n[2]);
  m.albedo = 0.99;
  m.g = 0.85;
  m.extinction.assign(m.voxel_count(), 0.0f);
  struct Ball {
    glm::dvec3 c;  // relative to the grid's minimum corner (m)
    double r;
  };
  const Ball balls[] = {{{400, 250, 225}, 190}, {{250, 220, 200}, 140}, {{560, 230, 250}, 150}, {{420, 380, 215}, 120}};
  for (std::uint32_t z = 0; z < n[2]; ++z)
    for (std::uint32_t y = 0; y < n[1]; ++y)
      for (std::uint32_t x = 0; x < n[0]; ++x) {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) * m.spacing_m;
        double d = 0.0;
        for (const Ball& b : balls) d = std::max(d, 1.0 - smoothstep(b.r - 25.0, b.r + 25.0, glm::length(p - b.c)));
        d *= smoothstep(90.0, 140.0, p.y);  // a flat base
        m.extinction[m.index(x, y, z)] = static_cast<float>(0.04 * d);
      }
  CloudLighting& l = out.lighting;
  l.sun_travel = glm::normalize(glm::dvec3(-0.6, -0.55, -0.58));  // sun behind the camera's right, 33 deg up
  l.sun_irradiance = 1.0;
  l.sky_zenith = 0.02;
  l.sky_horizon = 0.06;
  CloudCamera& c = out.camera;
  c.position_m = {300.0, 1150.0, 1500.0};
  c.forward = glm::normalize(glm::dvec3(0.0, 1250.0, 0.0) - c.position_m);
  c.vertical_fov_rad = 0.42;
  c.width = w;
  c.height = h;
  return true;
}

}  // namespace brume::clouds::ground_truth

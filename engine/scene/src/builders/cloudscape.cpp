// Cloudscape: seeded value-noise fBm clouds, a sun, a sky and a ground plane.
#include "brume/scene/cloudscape.hpp"

#include <algorithm>
#include <cmath>

#include "brume/math/split_mix64.hpp"
#include "geometry.hpp"

namespace brume::scene {
namespace {

// Integer lattice hash (SplitMix64's finaliser over the packed coordinates and seed): the same
// value on every platform, no state.
float lattice(std::uint64_t seed, std::int64_t x, std::int64_t y, std::int64_t z) {
  std::uint64_t h = seed ^ (static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull) ^
                    (static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full) ^ (static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull);
  return static_cast<float>(math::SplitMix64::mix(h) >> 40) * (1.0f / 16777216.0f);
}

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }  // C2 quintic

float value_noise(std::uint64_t seed, float x, float y, float z) {
  const float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy), iz = static_cast<std::int64_t>(fz);
  const float u = fade(x - fx), v = fade(y - fy), w = fade(z - fz);
  float c[2][2][2];
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) c[k][j][i] = lattice(seed, ix + i, iy + j, iz + k);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  return lerp(lerp(lerp(c[0][0][0], c[0][0][1], u), lerp(c[0][1][0], c[0][1][1], u), v),
              lerp(lerp(c[1][0][0], c[1][0][1], u), lerp(c[1][1][0], c[1][1][1], u), v), w);
}

}  // namespace

DensityGrid cloud_density_grid(std::uint64_t seed) { return cloud_density_grid(seed, CloudGridShape{}); }

DensityGrid cloud_density_grid(std::uint64_t seed, const CloudGridShape& shape) {
  DensityGrid g;
  g.name = "cumulus";
  for (int i = 0; i < 3; ++i) g.size[i] = shape.size[i];
  g.values.resize(std::size_t(g.size[0]) * g.size[1] * g.size[2]);
  for (std::uint32_t z = 0; z < g.size[2]; ++z) {
    for (std::uint32_t y = 0; y < g.size[1]; ++y) {
      const float h = (static_cast<float>(y) + 0.5f) / static_cast<float>(g.size[1]);
      // Cumulus profile: rises fast above the base, rounds off towards the top.
      const float profile = std::clamp(h / 0.12f, 0.0f, 1.0f) * std::clamp((1.0f - h) / 0.45f, 0.0f, 1.0f);
      for (std::uint32_t x = 0; x < g.size[0]; ++x) {
        // In units of the first octave's feature size.
        const float px = static_cast<float>(x) * shape.cell_m[0] / shape.feature_m;
        const float py = static_cast<float>(y) * shape.cell_m[1] / shape.feature_m;
        const float pz = static_cast<float>(z) * shape.cell_m[2] / shape.feature_m;
        float sum = 0.0f, amp = 0.5f, freq = 1.0f;
        for (int o = 0; o < 5; ++o) {
          sum += amp * value_noise(seed + static_cast<std::uint64_t>(o), px * freq, py * freq, pz * freq);
          amp *= 0.5f;
          freq *= 2.03f;  // not 2: octaves' lattices never line up
        }
        // Cloud where the noise clears the coverage threshold; the profile thins it to nothing
        // at base and top. The gain of 6 gives soft edges about one cell wide.
        const float d = std::clamp((sum - shape.coverage) * 6.0f, 0.0f, 1.0f) * profile;
        const bool border = y == 0 || y + 1 == g.size[1];
        g.values[g.index(x, y, z)] = border ? 0.0f : d;
      }
    }
  }
  return g;
}

SceneData build_cloudscape(std::uint64_t seed) {
  SceneData s;
  s.name = "cloudscape";
  s.grids.push_back(cloud_density_grid(seed));
  CloudVolume c;
  c.bounds_min_m = {0.0f, kCloudBaseM, 0.0f};
  c.bounds_max_m = {kCloudGridSize[0] * kCloudCellM[0], kCloudBaseM + kCloudGridSize[1] * kCloudCellM[1],
                    kCloudGridSize[2] * kCloudCellM[2]};
  c.density_grid = 0;
  // kappa_t = 0.05/m at full density: a 20 m mean free path, typical of cumulus (~100 droplets
  // of ~10 um per cm^3).
  c.extinction_per_m = 0.05f;
  s.cloud_volumes.push_back(c);

  Material ground;
  ground.name = "ground";
  ground.base_color_factor = {0.20f, 0.24f, 0.16f, 1.0f};
  ground.metallic_factor = 0.0f;
  ground.roughness_factor = 1.0f;
  s.materials.push_back(ground);
  Primitive plane = geometry::plane(12000.0f, 12000.0f, 8, 8);
  plane.material = 0;
  s.meshes.push_back({"ground", {plane}});
  Node g{"ground", kNone, Transform{}, 0, kNone, kNone};
  g.local.translation_m = {2000.0f, 0.0f, 1200.0f};
  s.nodes.push_back(g);

  // Sun 35 degrees above the horizon; ~600 W/m^2 of visible light at the ground, slightly warm.
  s.lights.push_back({"sun", DirectionalLight{{620.0f, 600.0f, 560.0f}, 0.00465f, {}}});
  Node sun{"sun", kNone, Transform{}, kNone, kNone, 0};
  sun.local.rotation = glm::quat(look_at_rotation({0.0, 0.0, 0.0}, {-0.6, -0.5736, -0.557}));
  s.nodes.push_back(sun);
  s.sky = Sky{{0.02f, 0.04f, 0.10f}, {0.06f, 0.07f, 0.09f}};

  s.cameras.push_back(Camera{1.0f, 0.5f, 20000.0f, 0.0f});
  const CameraPath path = cloudscape_camera_path();
  Node cam{"camera", kNone, Transform{}, kNone, 0, kNone};
  cam.local.translation_m = glm::vec3(path.keyframes[0].position_m);
  cam.local.rotation = glm::quat(look_at_rotation(path.keyframes[0].position_m, path.keyframes[0].look_at_m));
  s.nodes.push_back(cam);
  return s;
}

CameraPath cloudscape_camera_path() {
  auto key = [](double t, glm::dvec3 p, glm::dvec3 target) {
    CameraKeyframe k;
    k.time_s = t;
    k.position_m = p;
    k.has_look_at = true;
    k.look_at_m = target;
    k.fov_deg = 65.0;
    return k;
  };
  CameraPath p;
  p.keyframes = {key(0.0, {-500.0, 300.0, 1200.0}, {2000.0, 1400.0, 1200.0}),
                 key(30.0, {1500.0, 600.0, 900.0}, {3000.0, 1500.0, 1500.0}),
                 key(50.0, {2600.0, 900.0, 1400.0}, {4500.0, 1800.0, 1200.0})};
  CameraSegment a;
  a.type = SegmentType::spline;
  a.ease = Ease::in;
  CameraSegment b = a;
  b.ease = Ease::out;
  p.segments = {a, b};
  return p;
}

}  // namespace brume::scene

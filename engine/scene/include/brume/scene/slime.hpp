// The `slime` procedural scene: animated metaballs flowing round an opaque head, polygonised each
// frame (the SSLPV paper's demo: the surface's topology changes every few frames).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/mesh_data.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

inline constexpr std::uint32_t kSlimeDefaultResolution = 64;  // grid points per axis
inline constexpr float kSlimeHalfExtent = 1.4f;                // the field's cube, metres
inline constexpr float kSlimeIso = 1.0f;

// Sum of r_i^2 / |p - c_i(t)|^2 over the balls: each ball alone is a sphere of radius r_i at
// the iso-value 1; close balls merge, distant ones split.
class SlimeField {
 public:
  explicit SlimeField(std::uint64_t seed, int balls = 9);

  [[nodiscard]] float operator()(glm::vec3 p, double time_s) const;
  [[nodiscard]] glm::vec3 centre(std::size_t ball, double time_s) const;
  [[nodiscard]] float radius(std::size_t ball) const { return balls_[ball].radius; }
  [[nodiscard]] std::size_t size() const { return balls_.size(); }

 private:
  struct Ball {
    float radius, orbit_radius, speed, phase, tilt, yaw, wobble;
  };
  std::vector<Ball> balls_;
};

// The slime surface at `time_s` on a resolution^3 grid over the field's cube.
[[nodiscard]] Primitive polygonise_slime(const SlimeField& field, double time_s,
                                         std::uint32_t resolution = kSlimeDefaultResolution);

// Head (opaque), the slime at t = 0 (translucent, mesh "slime", rebuilt per frame by the
// caller), a back light and a key spot light, an LpvVolume over the field's cube.
[[nodiscard]] SceneData build_slime(std::uint64_t seed = 1);
[[nodiscard]] CameraPath slime_camera_path();

}  // namespace brume::scene

// CameraPathPlayer: fixed-step playback of a camera path into a camera's Transform and Camera.
//
// The system that drives a Camera entity calls step() once per simulation tick and apply() on
// the entity's components; the ECS wiring lives with the registry (instantiate.hpp).
#pragma once

#include <cstdint>

#include "brume/scene/camera.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/transform.hpp"

namespace brume::scene {

class CameraPathPlayer {
 public:
  CameraPathPlayer(CameraPathSampler sampler, double step_s, bool loop);

  void step() { ++frame_; }
  void reset() { frame_ = 0; }
  [[nodiscard]] std::uint64_t frame() const { return frame_; }
  [[nodiscard]] double time_s() const;
  [[nodiscard]] CameraSample current() const { return sampler_.sample(time_s()); }

  // Writes position and rotation into `transform` (scale untouched) and the fov into `camera`.
  void apply(Transform& transform, Camera& camera) const;

 private:
  CameraPathSampler sampler_;
  double step_s_;
  bool loop_;
  std::uint64_t frame_ = 0;
};

}  // namespace brume::scene

// CameraPathPlayer: time from an integer tick count (no drift), optional looping.
#include "brume/scene/camera_path_player.hpp"

#include <cmath>

namespace brume::scene {

CameraPathPlayer::CameraPathPlayer(CameraPathSampler sampler, double step_s, bool loop)
    : sampler_(std::move(sampler)), step_s_(step_s), loop_(loop) {
  BRUME_ASSERT(step_s > 0.0 && std::isfinite(step_s), "step must be positive");
}

double CameraPathPlayer::time_s() const {
  const double t0 = sampler_.path().start_time_s();
  const double duration = sampler_.path().end_time_s() - t0;
  const double t = static_cast<double>(frame_) * step_s_;
  return t0 + (loop_ ? std::fmod(t, duration) : std::min(t, duration));
}

void CameraPathPlayer::apply(Transform& transform, Camera& camera) const {
  const CameraSample s = current();
  transform.translation_m = glm::vec3(s.position_m);
  transform.rotation = glm::quat(s.orientation);
  camera.vertical_fov_rad = static_cast<float>(s.vertical_fov_rad);
}

}  // namespace brume::scene

// CameraPathSampler: evaluates a validated CameraPath at any time (pure, deterministic).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "brume/scene/camera_path.hpp"

namespace brume::scene {

struct CameraSample {
  double time_s = 0.0;
  glm::dvec3 position_m{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  double vertical_fov_rad = 1.0471975511965976;
};

class CameraPathSampler {
 public:
  // The path must pass validate() (asserted): load paths through parse_camera_path.
  explicit CameraPathSampler(CameraPath path);

  // Clamped to [start, end]: before the first keyframe the camera waits there, after the last too.
  [[nodiscard]] CameraSample sample(double time_s) const;

  // Samples at start + i * step_s for i = 0 .. floor(duration / step_s): time is computed from the
  // integer step, never accumulated, so every run and platform gives the same times.
  [[nodiscard]] std::vector<CameraSample> sample_fixed_steps(double step_s) const;

  // Length of segment i's position curve in metres (walk: without the head bob).
  [[nodiscard]] double segment_length_m(std::size_t i) const;

  [[nodiscard]] const CameraPath& path() const { return path_; }

 private:
  struct ArcTable {
    std::vector<double> cumulative_m;  // at u = k / (size - 1)
  };
  [[nodiscard]] glm::dvec3 curve(std::size_t seg, double u) const;
  [[nodiscard]] glm::dvec3 curve_derivative(std::size_t seg, double u) const;
  [[nodiscard]] double arc_length(std::size_t seg, double u0, double u1) const;
  [[nodiscard]] double u_at_arc_length(std::size_t seg, double s_m) const;

  CameraPath path_;
  std::vector<glm::dvec3> tangents_;  // dP/dt (m/s) at each keyframe, shared by both neighbours
  std::vector<ArcTable> arc_;         // per segment
};

}  // namespace brume::scene

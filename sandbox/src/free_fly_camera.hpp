// FreeFlyCamera: WASD + mouse-look (right button held) + wheel for speed, in the window.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sandbox_session.hpp"

struct GLFWwindow;

namespace brume::sandbox {

class FreeFlyCamera {
 public:
  void set_pose(const CameraPose& pose);
  // Reads the keyboard and mouse (unless the UI wants them) and moves by dt seconds.
  void update(GLFWwindow* window, double dt_s, bool ui_wants_input);
  void add_scroll(double dy) { speed_m_per_s_ = std::clamp(speed_m_per_s_ * std::pow(1.2, dy), 0.1, 200.0); }
  [[nodiscard]] CameraPose pose() const;
  [[nodiscard]] double speed() const { return speed_m_per_s_; }

 private:
  glm::dvec3 position_m_{0.0};
  double yaw_rad_ = 0.0;    // about +Y; 0 looks down -Z
  double pitch_rad_ = 0.0;  // positive looks up
  double fov_rad_ = 1.0471975511965976;
  double speed_m_per_s_ = 3.0;
  bool dragging_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace brume::sandbox

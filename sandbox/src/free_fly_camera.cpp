// Free-fly camera controls: yaw/pitch from mouse drags, movement in the view's frame.
#include "free_fly_camera.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

namespace brume::sandbox {

void FreeFlyCamera::set_pose(const CameraPose& p) {
  position_m_ = p.position_m;
  const glm::dvec3 f = p.orientation * glm::dvec3(0, 0, -1);
  yaw_rad_ = std::atan2(-f.x, -f.z);
  pitch_rad_ = std::asin(std::clamp(f.y, -1.0, 1.0));
  fov_rad_ = p.vertical_fov_rad;
}

CameraPose FreeFlyCamera::pose() const {
  const glm::dquat yaw = glm::angleAxis(yaw_rad_, glm::dvec3(0, 1, 0));
  const glm::dquat pitch = glm::angleAxis(pitch_rad_, glm::dvec3(1, 0, 0));
  return {position_m_, yaw * pitch, fov_rad_};
}

void FreeFlyCamera::update(GLFWwindow* w, double dt, bool ui_wants_input) {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(w, &x, &y);
  const bool rmb = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && !ui_wants_input;
  if (rmb && dragging_) {
    constexpr double kRadPerPixel = 0.004;
    yaw_rad_ -= (x - last_x_) * kRadPerPixel;
    pitch_rad_ = std::clamp(pitch_rad_ - (y - last_y_) * kRadPerPixel, -1.55, 1.55);
  }
  dragging_ = rmb;
  last_x_ = x;
  last_y_ = y;
  if (ui_wants_input) return;
  const CameraPose p = pose();
  const glm::dvec3 fwd = p.orientation * glm::dvec3(0, 0, -1);
  const glm::dvec3 right = p.orientation * glm::dvec3(1, 0, 0);
  glm::dvec3 move(0.0);
  auto down = [&](int key) { return glfwGetKey(w, key) == GLFW_PRESS; };
  if (down(GLFW_KEY_W)) move += fwd;
  if (down(GLFW_KEY_S)) move -= fwd;
  if (down(GLFW_KEY_D)) move += right;
  if (down(GLFW_KEY_A)) move -= right;
  if (down(GLFW_KEY_E)) move.y += 1.0;
  if (down(GLFW_KEY_Q)) move.y -= 1.0;
  const double boost = down(GLFW_KEY_LEFT_SHIFT) ? 4.0 : 1.0;
  if (glm::length(move) > 0.0) position_m_ += glm::normalize(move) * speed_m_per_s_ * boost * dt;
}

}  // namespace brume::sandbox

// FrameView: the SoA snapshot of one frame that extract fills from the registry and passes read.
//
// After extract nothing reads the registry: a host engine with its own ECS fills a FrameView
// itself. Columns are std::vectors that clear() empties without freeing, so a FrameView reused
// frame after frame allocates only while the scene grows (it is the frame arena of the render
// layer). Units: metres, radians, W/sr, 1/m.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "brume/scene/participating_medium.hpp"

namespace brume::render {

struct CameraView {
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::mat4 view_proj{1.0f};
  glm::mat4 inv_view_proj{1.0f};
  glm::vec3 position_m{0.0f};
  float near_m = 0.05f;
  float far_m = 500.0f;
  float vertical_fov_rad = 1.0471976f;
  std::uint32_t width = 0;  // pixels
  std::uint32_t height = 0;
};

struct PointLightColumns {
  std::vector<glm::vec3> position_m;          // 12 B each
  std::vector<glm::vec3> intensity_w_per_sr;  // 12 B each
  [[nodiscard]] std::size_t size() const { return position_m.size(); }
};

struct DrawColumns {
  std::vector<std::uint32_t> mesh;  // 4 B each: index into the GpuScene's meshes
  std::vector<glm::mat4> world;     // 64 B each: object -> world
  [[nodiscard]] std::size_t size() const { return mesh.size(); }
};

// The one homogeneous medium the view is in (absent: clear air).
struct MediumView {
  bool present = false;
  scene::ParticipatingMedium medium;
};

struct FrameView {
  std::uint64_t frame = 0;
  double time_s = 0.0;
  CameraView camera;
  PointLightColumns point_lights;
  DrawColumns draws;
  MediumView medium;

  void clear() {
    point_lights.position_m.clear();
    point_lights.intensity_w_per_sr.clear();
    draws.mesh.clear();
    draws.world.clear();
    medium = {};
  }
};

}  // namespace brume::render

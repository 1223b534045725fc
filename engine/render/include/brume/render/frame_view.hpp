// FrameView: the SoA snapshot of one frame that extract fills from the registry and passes read.
//
// After extract nothing reads the registry: a host engine with its own ECS fills a FrameView
// itself. Columns are std::vectors that clear() empties without freeing, so a FrameView reused
// frame after frame allocates only while the scene grows (it is the frame arena of the render
// layer). Units: metres, radians, W/sr, W/m^2, W/(m^2 sr), 1/m.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "brume/scene/light_shadow.hpp"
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

// Light columns, one row per light entity in registry order. Directions are unit world vectors
// pointing the way the light travels (the node's -Z, glTF's convention).
struct PointLightColumns {
  std::vector<glm::vec3> position_m;          // 12 B each
  std::vector<glm::vec3> intensity_w_per_sr;  // 12 B each
  std::vector<float> range_m;                 // 4 B each, 0 = unbounded
  std::vector<scene::LightShadow> shadow;     // 8 B each
  [[nodiscard]] std::size_t size() const { return position_m.size(); }
  void clear() {
    position_m.clear();
    intensity_w_per_sr.clear();
    range_m.clear();
    shadow.clear();
  }
};

struct SpotLightColumns {
  std::vector<glm::vec3> position_m;          // 12 B each
  std::vector<glm::vec3> direction;           // 12 B each: cone axis, unit, world
  std::vector<glm::vec3> intensity_w_per_sr;  // 12 B each: on the axis
  std::vector<float> range_m;                 // 4 B each, 0 = unbounded
  std::vector<float> cos_inner;               // 4 B each: cos of the inner half-angle (> cos_outer)
  std::vector<float> cos_outer;               // 4 B each
  std::vector<scene::LightShadow> shadow;     // 8 B each
  [[nodiscard]] std::size_t size() const { return position_m.size(); }
  void clear() {
    position_m.clear();
    direction.clear();
    intensity_w_per_sr.clear();
    range_m.clear();
    cos_inner.clear();
    cos_outer.clear();
    shadow.clear();
  }
};

struct DirectionalLightColumns {
  std::vector<glm::vec3> direction;            // 12 B each: unit, world, the way the light travels
  std::vector<glm::vec3> irradiance_w_per_m2;  // 12 B each: on a surface facing the light
  std::vector<float> angular_radius_rad;       // 4 B each
  std::vector<scene::LightShadow> shadow;      // 8 B each
  [[nodiscard]] std::size_t size() const { return direction.size(); }
  void clear() {
    direction.clear();
    irradiance_w_per_m2.clear();
    angular_radius_rad.clear();
    shadow.clear();
  }
};

// The scene's Sky (scene/sky.hpp); absent: black where no geometry is, and no ambient term.
struct SkyView {
  bool present = false;
  glm::vec3 zenith_radiance_w_per_m2_sr{0.0f};
  glm::vec3 horizon_radiance_w_per_m2_sr{0.0f};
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
  SpotLightColumns spot_lights;
  DirectionalLightColumns directional_lights;
  SkyView sky;
  DrawColumns draws;
  MediumView medium;

  void clear() {
    point_lights.clear();
    spot_lights.clear();
    directional_lights.clear();
    sky = {};
    draws.mesh.clear();
    draws.world.clear();
    medium = {};
  }
};

}  // namespace brume::render

// A floor, a translucent sphere and the sky, and the check that a frame's G-buffer surface ids
// agree with the geometry each pixel's depth shows (shared by the null and GL tests).
#pragma once

#include <catch2/catch.hpp>

#include "brume/render/gbuffer_surface.hpp"
#include "light_frame.hpp"

namespace brume::test {

// The floor of light_floor_scene stays opaque; the sphere (radius 1 at (0, 1, 0)) gets the second
// of two translucent materials, so a wrong table index cannot pass as the right one.
inline scene::SceneData surface_id_scene() {
  scene::SceneData s = light_floor_scene(4.0f, {0, 1.5, 6}, {0, 1, 0}, true);
  scene::Material jade = s.materials[0];
  jade.name = "jade";
  jade.translucent = scene::TranslucentMaterial{};
  scene::Material wax = s.materials[0];
  wax.name = "wax";
  wax.translucent = scene::TranslucentMaterial{};
  wax.translucent->sigma_a_per_m = glm::vec3(1.0f);
  s.materials.push_back(jade);
  s.materials.push_back(wax);
  s.meshes[1].primitives[0].material = 2;
  add_light(s, scene::PointLight{glm::vec3(50.0f), 0.0f, {}}, {0, 4, 2});
  return s;
}

struct SurfaceIdCounts {
  std::size_t sky = 0, floor = 0, sphere = 0;
};

inline SurfaceIdCounts check_surface_ids(const LightFrameImages& f) {
  SurfaceIdCounts c;
  const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t i = std::size_t{y} * w + x;
      const float id = f.normal[4 * i + 3];
      if (!render::is_surface(id)) {
        REQUIRE(f.depth[i] == 1.0f);  // nothing drawn there
        ++c.sky;
        continue;
      }
      // Which surface the pixel shows, from its depth: the sphere's points are 1 from its centre.
      const glm::dvec3 p = pixel_world(f.view, x, y, f.depth[i]);
      const bool on_sphere = std::abs(glm::length(p - glm::dvec3(0, 1, 0)) - 1.0) < 0.02;
      const bool on_floor = std::abs(p.y) < 0.02;
      if (on_sphere == on_floor) continue;  // where the sphere meets the floor
      if (on_sphere) {
        REQUIRE(render::translucent_index_of(id) == 1);
        ++c.sphere;
      } else {
        REQUIRE(id == render::kSurfaceIdOpaque);
        ++c.floor;
      }
    }
  return c;
}

}  // namespace brume::test

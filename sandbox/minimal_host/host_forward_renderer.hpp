// HostForwardRenderer: the minimal host's own renderer for its geometry, in GL 4.5 of its own.
//
// A game engine draws and lights its scene itself and asks Brume only for the light in the media
// between the eye and its surfaces. This renderer is that engine's part: one forward pass per
// frame into its own colour (rgba16f, linear radiance) and depth (depth32f) textures, Lambert
// diffuse of every point, spot and directional light (no shadows, no specular), the sky's diffuse
// light and its radiance behind everything, the materials' emission. It uses no Brume code: its
// GL calls go straight to the driver (libOpenGL), on the context Brume's device also wraps, so the
// host calls Device::invalidate_state_cache() before it hands the frame to Brume.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <brume/brume.hpp>

#include "host_world.hpp"

namespace minimal_host {

class HostForwardRenderer {
 public:
  // The context must be current. On failure returns nullptr and says why in `error`.
  [[nodiscard]] static std::unique_ptr<HostForwardRenderer> create(const brume::scene::SceneData& assets,
                                                                   std::uint32_t width, std::uint32_t height,
                                                                   std::string& error);
  ~HostForwardRenderer();
  HostForwardRenderer(const HostForwardRenderer&) = delete;
  HostForwardRenderer& operator=(const HostForwardRenderer&) = delete;

  // Draws every entity with a mesh, lit by the lights and sky `view` holds (the host's own copy of
  // its world, filled by fill_frame_view), with its camera. With `fog`, light reaching a surface is
  // attenuated by the view's medium over the light-to-surface distance, as Brume's own lighting does.
  void draw(const HostWorld& world, const brume::render::FrameView& view, bool fog);

  [[nodiscard]] std::uint32_t color_texture() const { return color_; }  // GL name, rgba16f
  [[nodiscard]] std::uint32_t depth_texture() const { return depth_; }  // GL name, depth32f
  [[nodiscard]] std::uint32_t width() const { return width_; }
  [[nodiscard]] std::uint32_t height() const { return height_; }
  // The colour texture's RGBA as floats, bottom row first.
  [[nodiscard]] std::vector<float> read_color() const;

 private:
  HostForwardRenderer() = default;
  struct Primitive {
    std::uint32_t vao = 0, vbo = 0, ibo = 0;
    std::int32_t index_count = 0;
    glm::vec3 kd{0.0f}, emission{0.0f};
  };
  std::vector<std::vector<Primitive>> meshes_;
  std::uint32_t width_ = 0, height_ = 0;
  std::uint32_t color_ = 0, depth_ = 0, framebuffer_ = 0;
  std::uint32_t program_ = 0, sky_program_ = 0, empty_vao_ = 0;
};

}  // namespace minimal_host

// FigureFrame: one scene on the headless GL device through the Renderer and a list of modules, the
// camera placed by hand, for the figure tool's contact sheets.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/device.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::figures {

struct FigureCamera {
  glm::dvec3 eye{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  double vertical_fov_rad = 0.5;
};

class FigureFrame {
 public:
  // Uploads `scene`, spawns it and adds `modules` in order (the first module's passes run first
  // within a stage). The device must outlive the frame.
  static Result<std::unique_ptr<FigureFrame>> create(rhi::Device& device, jobs::JobSystem& jobs, const scene::SceneData& scene,
                                                     const render::RendererDesc& desc,
                                                     std::vector<std::unique_ptr<render::RenderModule>> modules);
  ~FigureFrame();
  FigureFrame(const FigureFrame&) = delete;
  FigureFrame& operator=(const FigureFrame&) = delete;

  Status render(const FigureCamera& camera);
  // The last frame's SceneColor after every module (linear radiance, rgba32f or rgba16f read as
  // float), bottom row first as GL stores it.
  [[nodiscard]] Result<std::vector<float>> scene_color() const;
  // The last frame's tone-mapped output, top row first, RGBA8.
  [[nodiscard]] Result<std::vector<std::uint8_t>> output_rgba8() const { return renderer_->read_output_rgba8(); }
  [[nodiscard]] render::Renderer& renderer() { return *renderer_; }

 private:
  FigureFrame(rhi::Device& device) : device_(device) {}
  rhi::Device& device_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_{};
  std::unique_ptr<render::Renderer> renderer_;
  std::uint64_t frame_ = 0;
};

}  // namespace brume::figures

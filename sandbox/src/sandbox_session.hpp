// SandboxSession: one loaded scene on one device: registry, GPU scene, renderer, camera path.
//
// Both front ends use it: the headless capture (fixed steps along the path, PNGs, report) and the
// window (the same frames, or a free-fly camera, with the UI on top).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "brume/base/error.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/scene_animation.hpp"
#include "brume/scene/scene_data.hpp"
#include "cli_options.hpp"
#include "parameter_catalog.hpp"
#include "sandbox_settings.hpp"

namespace brume::sandbox {

struct CameraPose {
  glm::dvec3 position_m{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  double vertical_fov_rad = 1.0471975511965976;
};

class SandboxSession {
 public:
  // Loads the scene and the camera path; uploads to `device`; adds `modules` (the sandbox's
  // by default) and applies the options' --set values.
  static Result<std::unique_ptr<SandboxSession>> create(const CliOptions& options, rhi::Device& device,
                                                        jobs::JobSystem& jobs);
  static Result<std::unique_ptr<SandboxSession>> create(const CliOptions& options, rhi::Device& device,
                                                        jobs::JobSystem& jobs,
                                                        std::vector<std::unique_ptr<render::RenderModule>> modules);
  ~SandboxSession();

  // Renders one frame with the camera at `pose` (the path's pose at time_s when absent).
  Status render_frame(std::uint64_t index, double time_s, const std::optional<CameraPose>& pose = std::nullopt);

  [[nodiscard]] CameraPose path_pose(double time_s) const;
  [[nodiscard]] const scene::CameraPathSampler& path() const { return *sampler_; }
  [[nodiscard]] double path_duration_s() const;
  [[nodiscard]] render::Renderer& renderer() { return *renderer_; }
  [[nodiscard]] rhi::Device& device() { return *device_; }
  [[nodiscard]] ecs::Registry& registry() { return registry_; }
  [[nodiscard]] const render::SceneInstance& instance() const { return instance_; }
  [[nodiscard]] const scene::SceneData& scene() const { return scene_; }
  [[nodiscard]] const render::GpuScene& gpu_scene() const { return gpu_; }
  [[nodiscard]] const render::FrameView& frame_view() const { return view_; }
  // Every parameter of the panels and --set; changes reach the renderer at the next frame.
  [[nodiscard]] ParameterCatalog& parameters() { return parameters_; }
  [[nodiscard]] const SandboxSettings& settings() const { return settings_; }
  // The medium the panels edit (the scene's first), nullptr when it has none.
  [[nodiscard]] scene::ParticipatingMedium* medium();

 private:
  SandboxSession() = default;
  // With the clouds module's sun set by angles: the scene's first DirectionalLight turned to it.
  void apply_cloud_sun();
  // The procedural scene's animation at `time_s`: node transforms in the registry, rebuilt meshes
  // in the GPU scene (the same time gives the same frame, whatever came before).
  Status apply_animation(double time_s);

  CliOptions options_;
  rhi::Device* device_ = nullptr;
  scene::SceneData scene_;
  std::unique_ptr<scene::CameraPathSampler> sampler_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance instance_;
  std::unique_ptr<render::Renderer> renderer_;
  render::FrameView view_;
  SandboxSettings settings_;
  ParameterCatalog parameters_;
  scene::SceneAnimation animation_;
};

}  // namespace brume::sandbox

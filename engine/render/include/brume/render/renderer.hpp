// Renderer: builds, compiles and executes each frame's graph: core passes plus the enabled modules'.
//
// The frame is composed in stages (render_module.hpp, engine/render/README.md): the core's
// `scene-gbuffer`; the surfaces stage, opened by the core's `scene-lighting` (direct light into
// SceneColor) and followed by the modules' surface contributions; the media and clouds stages,
// each module composing onto SceneColor; then `scene-tonemap` into the renderer's output texture
// (RGBA8, sRGB-encoded). Modules run in the order they were added within each stage.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/framebuffer_cache.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/host_targets.hpp"
#include "brume/render/light_cull.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shadow_passes.hpp"

namespace brume::render {

class HostTargetPasses;

struct RendererDesc {
  std::uint32_t width = 640;
  std::uint32_t height = 360;
  float exposure = 1.0f;
  bool aces = true;                 // filmic curve; false = Reinhard
  bool parallel_recording = true;   // record independent passes on the job system
  LightCullDesc light_cull{};       // the cutoffs of the light tiles (light_cull.hpp)
  // Caps every shadow map's resolution (a power of two in [64, 4096]); a null device rasterises the
  // maps on the CPU, where the cost grows with the texel count (docs/render/shadows.md).
  std::uint32_t max_shadow_resolution = 4096;
};

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(rhi::Device& device, jobs::JobSystem& jobs,
                                                  const GpuScene& scene, const RendererDesc& desc);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Adds and initialises a module (its persistent resources are created now).
  Status add_module(std::unique_ptr<RenderModule> module);
  [[nodiscard]] RenderModule* module(std::string_view name) const;
  void set_module_enabled(std::string_view name, bool enabled);
  [[nodiscard]] bool module_enabled(std::string_view name) const;
  [[nodiscard]] std::vector<std::string_view> module_names() const;

  void set_exposure(float exposure) { desc_.exposure = exposure; }
  // Debug view: the G-buffer drawn as lines (needs Capabilities::polygon_mode_line; else ignored).
  void set_wireframe(bool on) { wireframe_ = on; }
  [[nodiscard]] bool wireframe() const { return wireframe_; }
  [[nodiscard]] float exposure() const { return desc_.exposure; }

  // One frame: modules' extract, graph build, compile, execute. The FrameView's camera size
  // must equal the renderer's.
  Status render(const ecs::Registry& registry, const FrameView& view);
  // Host-target mode (host_targets.hpp): the host drew and lit its geometry into `targets`; Brume
  // reads their depth, runs the media and clouds stages and writes the composed linear radiance
  // back into `targets.color`. Targets that fail validate_host_targets render nothing.
  Status render(const ecs::Registry& registry, const FrameView& view, const HostTargets& targets);

  // The last frame's output, top row first, tightly packed RGBA8.
  [[nodiscard]] Result<std::vector<std::uint8_t>> read_output_rgba8() const;
  [[nodiscard]] rhi::TextureHandle output() const { return output_; }
  [[nodiscard]] std::uint32_t width() const { return desc_.width; }
  [[nodiscard]] std::uint32_t height() const { return desc_.height; }

  [[nodiscard]] const graph::FrameGraph& graph() const { return *graph_; }
  // Timings of `frame` (CPU per pass at once; GPU a few frames later), nullptr once forgotten.
  [[nodiscard]] const graph::FrameTimings* timings(std::uint64_t frame) const { return graph_->timings(frame); }
  [[nodiscard]] std::uint64_t frames_rendered() const { return frames_; }

 private:
  Renderer(rhi::Device& device, jobs::JobSystem& jobs, const GpuScene& scene, const RendererDesc& desc);
  Status init_core();
  Status render_frame(const ecs::Registry& registry, const FrameView& view, const HostTargets* host);
  void add_gbuffer_pass(const FrameView& view, const CameraBlock& camera);
  // `scene-light-upload` and `scene-light-cull` (SceneLights, published), culled against SceneGBuffer's depth.
  void add_scene_lights(const FrameView& view, bool media_active);
  // `scene-lighting` (SceneColor), after add_scene_lights.
  void add_lighting_pass(const FrameView& view, const CameraBlock& camera, bool media_active);
  void add_tonemap_pass();

  rhi::Device& device_;
  jobs::JobSystem& jobs_;
  const GpuScene& scene_;
  RendererDesc desc_;
  std::unique_ptr<RhiFrameBackend> backend_;
  std::unique_ptr<graph::FrameGraph> graph_;
  std::unique_ptr<FramebufferCache> framebuffers_;
  std::unique_ptr<ShadowPasses> shadows_;
  std::unique_ptr<HostTargetPasses> host_passes_;  // made by the first host-target frame

  struct ModuleSlot {
    std::unique_ptr<RenderModule> module;
    bool enabled = true;
  };
  std::vector<ModuleSlot> modules_;

  rhi::SamplerHandle linear_clamp_, nearest_clamp_;
  rhi::PipelineHandle gbuffer_pipeline_, gbuffer_wire_pipeline_;
  bool wireframe_ = false;
  rhi::ShaderHandle gbuffer_shader_;
  FullscreenPipeline lighting_, tonemap_;
  LightCullPipeline light_cull_;
  rhi::SamplerHandle shadow_compare_;
  rhi::TextureHandle output_;
  std::uint64_t frames_ = 0;
};

}  // namespace brume::render

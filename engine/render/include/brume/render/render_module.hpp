// RenderModule: what a technique implements to take part in a frame (init, extract, add_passes).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/framebuffer_cache.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/module_parameters.hpp"
#include "brume/render/uniform_blocks.hpp"

namespace brume::jobs {
class JobSystem;
}
namespace brume::rhi {
class Device;
}

namespace brume::render {

// The stages a frame is composed in, in the order the renderer runs them (engine/render/README.md):
// after the core's G-buffer and shadow maps, `surfaces` (the core's direct lighting writes
// SceneColor, then modules add to it), `media` (SceneColor <- T * SceneColor + in-scatter), `clouds`
// (composited by depth); then the core's tone map. A module takes part in any of them.
enum class Stage : std::uint8_t { surfaces = 0, media = 1, clouds = 2 };
inline constexpr std::array<Stage, 3> kStageOrder{Stage::surfaces, Stage::media, Stage::clouds};
using StageMask = std::uint32_t;
[[nodiscard]] constexpr StageMask stage_bit(Stage s) { return StageMask{1} << static_cast<unsigned>(s); }
[[nodiscard]] constexpr std::string_view to_string(Stage s) {
  switch (s) {
    case Stage::surfaces: return "surfaces";
    case Stage::media: return "media";
    case Stage::clouds: return "clouds";
  }
  return "?";
}

// What the core gives modules (the frame's lights are the SceneLights entry). The camera is this frame's (copy them into execute
// lambdas); the samplers and the framebuffer cache live as long as the renderer.
struct ModuleContext {
  rhi::Device& device;
  jobs::JobSystem& jobs;
  const GpuScene& scene;
  FramebufferCache& framebuffers;
  CameraBlock camera;
  rhi::SamplerHandle linear_clamp;
  rhi::SamplerHandle nearest_clamp;
  // True when an enabled module takes part in the media stage this frame: surface radiance is then
  // attenuated between each light and the surface, and the media stage attenuates it towards the eye.
  bool media_active = false;
};

// The core's full-screen triangle vertex stage (outputs v_uv at location 0), for deferred passes.
[[nodiscard]] rhi::StageSource fullscreen_vertex_stage();

class RenderModule {
 public:
  virtual ~RenderModule() = default;

  // kebab-case, the prefix of the module's pass and resource names ("airlight").
  [[nodiscard]] virtual std::string_view name() const = 0;

  // Creates persistent GPU resources (tables, pipelines). Called once, on the device's thread.
  virtual Status init(ModuleContext& ctx) = 0;

  // Reads what the module needs beyond the core FrameView (its own components). The only
  // place a module may read the registry; runs before add_passes, every frame.
  virtual Status extract(const ecs::Registry& registry, const FrameView& view) {
    (void)registry;
    (void)view;
    return {};
  }

  // The stages the module takes part in (stage_bit(...) | ...); add_passes is called once per stage.
  [[nodiscard]] virtual StageMask stages() const = 0;

  // Declares the module's passes of `stage` for this frame, reading and adding blackboard
  // entries. A module that adds to the frame's radiance reads the current SceneColor and replaces
  // it with the version it wrote (DeferredPass's compose modes do both), so no stage discards
  // another's output.
  virtual Status add_passes(graph::FrameGraph& graph, const FrameView& view, ModuleContext& ctx, Stage stage) = 0;

  // The module's tunable parameters, for hosts that list and change them by name; nullptr if none.
  virtual ParameterSet* parameters() { return nullptr; }
};

}  // namespace brume::render

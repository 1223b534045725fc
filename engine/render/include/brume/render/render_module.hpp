// RenderModule: what a technique implements to take part in a frame (init, extract, add_passes).
#pragma once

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

// What the core gives modules. The blocks are this frame's values (copy them into execute
// lambdas); the samplers and the framebuffer cache live as long as the renderer.
struct ModuleContext {
  rhi::Device& device;
  jobs::JobSystem& jobs;
  const GpuScene& scene;
  FramebufferCache& framebuffers;
  CameraBlock camera;
  PointLightsBlock lights;
  rhi::SamplerHandle linear_clamp;
  rhi::SamplerHandle nearest_clamp;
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

  // Declares the module's passes for this frame, reading and adding blackboard entries.
  virtual Status add_passes(graph::FrameGraph& graph, const FrameView& view, ModuleContext& ctx) = 0;

  // The module's tunable parameters, for hosts that list and change them by name; nullptr if none.
  virtual ParameterSet* parameters() { return nullptr; }
};

}  // namespace brume::render

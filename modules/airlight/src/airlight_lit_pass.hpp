// AirlightLitPass: a full-screen pass over the G-buffer that also reads the frame's light buffer.
//
// render::DeferredPass binds the PointLightsBlock (16 point lights at most); the airlight needs every
// light of the frame, which the core publishes as SceneLights (light_records.hpp). This pass is
// DeferredPass's two compose modes (added onto SceneColor, or SceneColor read and replaced) with
// SceneLights' light buffer read (storage) and bound at BRUME_SSBO_LIGHTS; the shader includes
// lights.glsl with BRUME_LIGHTS_NO_GRID (every point light is walked, not a tile list: the
// medium's glow has no hard edge, so no cutoff error enters).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/deferred_pass.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/render_module.hpp"

namespace brume::airlight {

struct AirlightLitPassDesc {
  std::string_view name{};
  rhi::StageSource fragment{};
  rhi::CpuFragmentKernel cpu_fragment{};
  // add_to_scene_color or over_scene_color (render::DeferredCompose); new_output is not used here.
  render::DeferredCompose compose = render::DeferredCompose::over_scene_color;
  std::string_view output_name{};  // over_scene_color: the texture written
  graph::TextureFormat output_format = graph::TextureFormat::kRGBA32F;
};

class AirlightLitPass {
 public:
  AirlightLitPass() = default;
  [[nodiscard]] static Result<AirlightLitPass> create(rhi::Device& device, const AirlightLitPassDesc& desc);
  AirlightLitPass(AirlightLitPass&& o) noexcept;
  AirlightLitPass& operator=(AirlightLitPass&& o) noexcept;
  AirlightLitPass(const AirlightLitPass&) = delete;
  AirlightLitPass& operator=(const AirlightLitPass&) = delete;
  ~AirlightLitPass();

  [[nodiscard]] bool valid() const { return device_ != nullptr; }

  // Needs SceneGBuffer, SceneColor and SceneLights on the blackboard (errors name the pass and the
  // entry); republishes SceneColor. `block` is the std140 pass block's bytes.
  Result<render::DeferredPassOutputs> add(graph::FrameGraph& graph, const render::FrameView& view,
                                          const render::ModuleContext& ctx,
                                          std::span<const render::DeferredInput> inputs,
                                          std::span<const std::byte> block) const;

 private:
  void release();

  rhi::Device* device_ = nullptr;
  render::FullscreenPipeline pipeline_{};
  std::string name_;
  std::string output_name_;
  graph::TextureFormat output_format_ = graph::TextureFormat::kRGBA32F;
  render::DeferredCompose compose_ = render::DeferredCompose::over_scene_color;
};

}  // namespace brume::airlight

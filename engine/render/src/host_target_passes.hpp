// The passes of host-target mode: the G-buffer implied by the host's depth, and the copy of the composed colour into the host's.
#pragma once

#include <cstdint>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/framebuffer_cache.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

class HostTargetPasses {
 public:
  [[nodiscard]] static Result<HostTargetPasses> create(rhi::Device& device);
  HostTargetPasses() = default;
  HostTargetPasses(HostTargetPasses&& o) noexcept;
  HostTargetPasses& operator=(HostTargetPasses&& o) noexcept;
  HostTargetPasses(const HostTargetPasses&) = delete;
  HostTargetPasses& operator=(const HostTargetPasses&) = delete;
  ~HostTargetPasses();

  // `scene-host-gbuffer`: reads the host's depth (imported), writes normal (surface id), albedo,
  // specular and emission as host_gbuffer.frag says; returns the entry with `depth` as its depth.
  [[nodiscard]] SceneGBuffer add_gbuffer(graph::FrameGraph& graph, FramebufferCache& framebuffers,
                                         graph::TextureHandle depth, std::uint32_t width, std::uint32_t height,
                                         rhi::SamplerHandle nearest) const;
  // `scene-host-composite`: `composed` (the last SceneColor, rgba16f or rgba32f) texel for texel
  // into the host's colour (its current version, either format); returns the version written.
  [[nodiscard]] graph::TextureHandle add_composite(graph::FrameGraph& graph, FramebufferCache& framebuffers,
                                                   graph::TextureHandle composed, graph::TextureHandle host_color,
                                                   rhi::SamplerHandle nearest) const;

 private:
  void release();
  rhi::Device* device_ = nullptr;
  rhi::ShaderHandle shader_;
  rhi::PipelineHandle pipeline_;
  FullscreenPipeline composite_;
};

}  // namespace brume::render

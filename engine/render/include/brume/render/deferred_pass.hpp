// DeferredPass: a module's full-screen pass over the core G-buffer, declared in a few lines.
//
// Modelled on Granite's RenderPassInterface: the object owns what every deferred pass repeats
// (the full-screen pipeline and its CPU twin, the G-buffer reads, the imported look-up
// textures, one colour output and the pass's uniform block), so a module supplies only its
// fragment stage, its inputs and its block. Bindings the fragment stage sees:
//   BRUME_UBO_CAMERA                     this frame's CameraBlock
//   BRUME_UBO_PASS                       the module's block (a std140 mirror, trivially copyable)
//   BRUME_SSBO_LIGHTS, BRUME_SSBO_LIGHT_GRID  SceneLights: every light and the tile lists (lights.glsl)
//   BRUME_TEX_GBUFFER_*                  the G-buffer (gbuffer_inputs.glsl), nearest sampler
//   BRUME_TEX_MODULE_FIRST + i           inputs[i] with the sampler given for it
//   BRUME_TEX_SCENE_COLOR                the current SceneColor (compose = over_scene_color only)
// and it writes colour location 0 of its output, as `compose` says.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/rhi/cpu_raster.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

struct ModuleContext;

// How a deferred pass's output joins the frame.
enum class DeferredCompose : std::uint8_t {
  // A new texture `output_name`, every pixel written, nothing loaded (tables, intermediate images).
  new_output,
  // Added onto the current SceneColor (additive blending, the target loaded): a surface-stage
  // contribution such as subsurface light or the airlight onto surfaces. The pass replaces the
  // blackboard's SceneColor with the version it wrote; `output_name` is unused.
  add_to_scene_color,
  // Reads the current SceneColor (sampled at BRUME_TEX_SCENE_COLOR, nearest) and writes a new
  // texture `output_name` that replaces it on the blackboard: a media or clouds stage, e.g.
  // SceneColor <- T * SceneColor + in-scatter.
  over_scene_color,
};

struct DeferredPassDesc {
  std::string_view name{};         // kebab-case with the module prefix ("airlight-resolve")
  rhi::StageSource fragment{};     // GLSL; v_uv at location 0 from the core full-screen vertex stage
  // The fragment stage's CPU twin (cpu_raster.hpp; v_uv is varyings[0]): with it the null device
  // draws the pass; without, the null device records it only.
  rhi::CpuFragmentKernel cpu_fragment{};
  std::string_view output_name{};  // the transient the pass writes ("airlight-scene-color")
  graph::TextureFormat output_format = graph::TextureFormat::kRGBA16F;
  DeferredCompose compose = DeferredCompose::new_output;
};

// A persistent RHI texture the pass samples: imported into the graph each frame under `name`.
struct DeferredInput {
  std::string_view name{};
  rhi::TextureHandle texture{};
  rhi::SamplerHandle sampler{};
};

struct DeferredPassOutputs {
  graph::TextureHandle color;                // the output, as written
  std::vector<graph::TextureHandle> inputs;  // the imported inputs, in the order given
};

class DeferredPass {
 public:
  DeferredPass() = default;
  [[nodiscard]] static Result<DeferredPass> create(rhi::Device& device, const DeferredPassDesc& desc);
  DeferredPass(DeferredPass&& o) noexcept;
  DeferredPass& operator=(DeferredPass&& o) noexcept;
  DeferredPass(const DeferredPass&) = delete;
  DeferredPass& operator=(const DeferredPass&) = delete;
  ~DeferredPass();

  [[nodiscard]] bool valid() const { return device_ != nullptr; }
  [[nodiscard]] std::string_view name() const { return name_; }
  [[nodiscard]] rhi::PipelineHandle pipeline() const { return pipeline_.pipeline; }

  // Adds this frame's pass (size of the view's camera). Needs SceneGBuffer on the blackboard, and
  // SceneColor for the compose modes that read it (which also replace it); errors name the pass.
  template <class Block>
  Result<DeferredPassOutputs> add(graph::FrameGraph& graph, const FrameView& view, const ModuleContext& ctx,
                                  std::span<const DeferredInput> inputs, const Block& block) const {
    static_assert(std::is_trivially_copyable_v<Block>, "a uniform block mirror must be trivially copyable");
    static_assert(sizeof(Block) % 16 == 0, "a std140 block mirror is a whole number of vec4s");
    return add_with_bytes(graph, view, ctx, inputs,
                          std::span<const std::byte>(reinterpret_cast<const std::byte*>(&block), sizeof(Block)));
  }

 private:
  Result<DeferredPassOutputs> add_with_bytes(graph::FrameGraph& graph, const FrameView& view,
                                             const ModuleContext& ctx, std::span<const DeferredInput> inputs,
                                             std::span<const std::byte> block) const;
  void release();

  rhi::Device* device_ = nullptr;
  FullscreenPipeline pipeline_{};
  std::string name_;
  std::string output_name_;
  graph::TextureFormat output_format_ = graph::TextureFormat::kRGBA16F;
  DeferredCompose compose_ = DeferredCompose::new_output;
};

}  // namespace brume::render

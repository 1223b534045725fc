// ShadowPasses: the frame's shadow-map depth passes (scene-shadow-point, -spot, -directional) and the ShadowMaps they publish.
//
// One pass per light type, so the frame's timings show each type's cost; a pass draws every
// shadowed light of its type, face by face, with every non-emissive primitive of the view's draws
// as a caster (an emitter is a light's visible body, e.g. a lantern's globe around its point
// light, and must not shadow it), into its layers of the frame's depth array (one
// framebuffer per layer, viewport = the map's resolution). The first pass creates the array and
// uploads the records; the others load it and draw their own layers. No light with
// shadow.enabled: no pass and no ShadowMaps entry. Passes whose maps nobody reads are culled by
// the graph. On the null device the maps come from the CPU rasteriser (a vertex kernel only).
#pragma once

#include <memory>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/framebuffer_cache.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/shadow_fit.hpp"
#include "brume/render/shadow_maps.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

// Receiver offsets of the lookup (ShadowRecord::bias.xy), in texels of the receiver's face. The
// defaults are measured (docs/render/shadow_bias.md, brume-shadow-bias): on the cathedral and
// atrium no offset along the normal gives acne on most lit surfaces facing the light, half a
// texel removes it, and from 1.5 texels on thin pillars start to self-shadow; 1 and 1 sits in the
// middle of the clean region, with one peter-panning pixel of 125k lit pairs.
struct ShadowBias {
  float normal_texels = 1.0f;  // along the surface normal
  float light_texels = 1.0f;   // towards the light
};

// Per light in FrameView order (point lights, spot lights, directional lights, concatenated):
// its shadow index, or -1 when it casts none. The lighting pass writes these into its light
// records (intensity_shadow.a); shadow index k is ShadowMaps::records_host[k].
[[nodiscard]] std::vector<int> shadow_indices(const FrameView& view);

// The frame's shadow records (matrices, layers, resolutions, bias) without drawing anything:
// what ShadowPasses::add publishes. `scene` bounds the unbounded lights' far planes and the
// cascades (ShadowPasses::scene_bounds).
struct ShadowLayout {
  std::vector<ShadowRecord> records;
  std::uint32_t size = 0;    // texels per side of the array's layers
  std::uint32_t layers = 0;
};
// `max_resolution` caps every map's resolution (both are powers of two).
[[nodiscard]] ShadowLayout layout_shadows(const FrameView& view, const WorldBounds& scene, const ShadowBias& bias,
                                          std::uint32_t max_resolution = scene::kMaxShadowResolution);

class ShadowPasses {
 public:
  // The depth pipeline, the comparison sampler and the fallbacks. Culling reads the GpuScene's mesh
  // bounds each frame, so `scene` must outlive the ShadowPasses.
  [[nodiscard]] static Result<std::unique_ptr<ShadowPasses>> create(rhi::Device& device, const GpuScene& scene);
  ~ShadowPasses();
  ShadowPasses(const ShadowPasses&) = delete;
  ShadowPasses& operator=(const ShadowPasses&) = delete;

  // Adds this frame's passes and publishes ShadowMaps (nothing when no light casts a shadow).
  Status add(graph::FrameGraph& graph, const FrameView& view, FramebufferCache& framebuffers) const;

  void set_bias(const ShadowBias& bias) { bias_ = bias; }
  [[nodiscard]] const ShadowBias& bias() const { return bias_; }
  // Caps every map's resolution (e.g. for CPU-rasterised frames on the null device, whose cost
  // grows with the texel count: docs/render/shadows.md). A power of two in [64, 4096], else an
  // error naming the value; the default is no cap (4096).
  Status set_max_resolution(std::uint32_t texels);
  [[nodiscard]] std::uint32_t max_resolution() const { return max_resolution_; }

  // Bind with the ShadowMaps depth at BRUME_TEX_SHADOW_MAPS: less_equal comparison, linear, clamp.
  [[nodiscard]] rhi::SamplerHandle compare_sampler() const { return compare_sampler_; }
  // For passes that include shadow_common.glsl in frames without ShadowMaps: a 1x1x1 depth32f
  // array holding 1 and a buffer of one ShadowRecord (never read: every shadow index is -1).
  [[nodiscard]] rhi::TextureHandle fallback_maps() const { return fallback_maps_; }
  [[nodiscard]] rhi::BufferHandle fallback_records() const { return fallback_records_; }

  // World bounds of the view's draws (mesh bounds under the draws' matrices).
  [[nodiscard]] WorldBounds scene_bounds(const FrameView& view) const;

 private:
  explicit ShadowPasses(rhi::Device& device) : device_(device) {}
  // Object-space bounds of a mesh (empty for an index past the scene's meshes).
  [[nodiscard]] WorldBounds mesh_bounds(std::uint32_t mesh_index) const;

  rhi::Device& device_;
  const GpuScene* scene_ = nullptr;
  ShadowBias bias_{};
  std::uint32_t max_resolution_ = scene::kMaxShadowResolution;
  rhi::ShaderHandle shader_;
  rhi::PipelineHandle pipeline_;
  rhi::SamplerHandle compare_sampler_;
  rhi::TextureHandle fallback_maps_;
  rhi::BufferHandle fallback_records_;
};

}  // namespace brume::render

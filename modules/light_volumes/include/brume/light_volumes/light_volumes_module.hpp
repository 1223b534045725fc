// LightVolumesModule: technique 2 in the frame — in-scatter over the lit parts of each view ray from polygonal light volumes.
//
// Media stage, after the airlight (engine/render/README.md's composition): for every light with a
// shadow map (render::ShadowMaps) — spot (one face, or six for wide cones), point (six cube faces),
// directional (its last, widest cascade) — each face's light-volume mesh is built on the GPU from
// the shadow map (light_volume_draw.hpp: a grid of one vertex per `mesh_step` texels, displaced to
// the stored depth, closed by the side faces) and rasterised from the camera into the rgba32f
// `light-volumes-inscatter` with additive blending: +F(t) on back faces, −F(t) on front faces, t
// the fragment's eye distance clamped to the pixel's scene depth, depth clamp on (the near plane
// clips nothing). F is the airlight along the ray from the eye with the exact-HG H table for the
// medium's g (airlight's table and GLSL), so anisotropic scattering is the default; a spot light
// also clamps t to the ray's stretch inside its cone. `light-volumes-compose` then adds the target
// onto SceneColor. A spot light without a shadow map is one full-screen draw of its cone interval;
// other lights without a map are not drawn here (the airlight's unshadowed La
// covers point lights); point lights with one are left out of airlight-resolve's La through
// airlight::AirlightShadowedLightsExcluded, which the module publishes in the surfaces stage.
// On the null device both passes run their CPU twins (light_volumes_kernels.hpp).
//
// `method` picks how the shadowed lights' in-scatter is computed (the frame's default; the
// *_method arrays override it per light): light_volumes as above; raymarch, the pass `light-volumes-raymarch` in place of the
// accumulate, one full-screen draw per shadow face marching `march_samples` midpoint samples (not
// jittered) against the mesh's surface (the brute-force reference, in the frame); analytic, no
// shadows: each shadowed spot light drawn as its unshadowed cone (`light-volumes-unshadowed`), each
// shadowed point light left to airlight-resolve's unshadowed La, directional lights not drawn.
#pragma once

#include <array>
#include <memory>

#include "brume/render/module_parameters.hpp"
#include "brume/render/render_module.hpp"

namespace brume::light_volumes {

inline constexpr int kMinMeshStep = 0;
inline constexpr int kMaxMeshStep = 16;
// mesh_step 0 (auto): the smallest step that leaves at most this many grid cells per side of a face.
inline constexpr int kAutoMeshCells = 128;

// The step a face of r texels gets: `mesh_step`, or for 0 the auto step ceil((r - 1) / kAutoMeshCells).
[[nodiscard]] int mesh_step_for(int mesh_step, int resolution);

inline constexpr int kMinMarchSamples = 1;
inline constexpr int kMaxMarchSamples = 4096;

enum class LightVolumesMethod { light_volumes = 0, raymarch = 1, analytic = 2 };
// Per-light overrides of the method: the first kMethodOverrides lights of each type, by their index
// in the FrameView's point / spot / directional list (extraction order).
inline constexpr int kMethodOverrides = 4;
inline constexpr int kMethodDefault = -1;  // an override slot that keeps LightVolumesModuleDesc::method
// wireframe: each face's light-volume mesh drawn over the frame as lines (GL; the null device draws no lines).
enum class LightVolumesDebug { none = 0, wireframe = 1 };

struct LightVolumesModuleDesc {
  bool enabled = true;
  LightVolumesMethod method = LightVolumesMethod::light_volumes;
  // kMethodDefault or a LightVolumesMethod, per light: one light analytic, another light volumes,
  // another ray marched in the same frame. A shadowed point light that is analytic while another
  // light is not is drawn here unshadowed (F over the ray to the scene depth), since
  // airlight-resolve then leaves every shadowed point light to this module.
  std::array<int, kMethodOverrides> point_method{kMethodDefault, kMethodDefault, kMethodDefault, kMethodDefault};
  std::array<int, kMethodOverrides> spot_method{kMethodDefault, kMethodDefault, kMethodDefault, kMethodDefault};
  std::array<int, kMethodOverrides> directional_method{kMethodDefault, kMethodDefault, kMethodDefault, kMethodDefault};
  int march_samples = 64;  // raymarch: midpoint samples per shadow face, kMinMarchSamples .. kMaxMarchSamples
  // Texels per grid cell of the light-volume mesh, kMinMeshStep .. kMaxMeshStep; 0 = auto (one
  // vertex per texel up to 129^2 texels, coarser above: a 1024^2 face at step 8, 16x fewer
  // vertices for a rasteriser that runs on the CPU, such as llvmpipe).
  int mesh_step = 0;
  // Drop the faces whose light volume lies outside the camera's view pyramid (no pixel changes).
  bool cull_faces = true;
  // Draw each face's mesh through its index buffer (each node shaded once); false: one vertex per
  // triangle corner, the same triangles (a benchmark's baseline).
  bool indexed_draw = true;
  // Depth-test the faces against the scene depth and add each face's culled crossings as one
  // full-screen term (kDepthTestPush in light_volume_draw.hpp); false: every face fragment shaded,
  // the benchmark's baseline.
  bool depth_test = true;
  LightVolumesDebug debug = LightVolumesDebug::none;
  int h_size_a = 512;   // the exact-HG H table (BRUME_AIRLIGHT_H_SIZE_A / _B: airlight's own sizes)
  int h_size_b = 1024;
};

// Blackboard entry: the accumulated in-scatter of this frame's light volumes (rgba32f, alpha 0),
// before it is added onto SceneColor.
struct LightVolumesInscatter {
  static constexpr std::string_view kBlackboardName = "light-volumes-inscatter";
  graph::TextureHandle color;
  int faces = 0;  // draws: one per shadow face, plus the eye terms
};

// Parameters (render::ParameterSet):
//   light-volumes.enabled    boolean
//   light-volumes.mesh_step  integer in [0, 16] (0 = auto)
//   light-volumes.method     one of light_volumes|raymarch|analytic
//   light-volumes.march_samples  integer in [1, 4096]
//   light-volumes.debug      one of none|wireframe
//   light-volumes.method.point0 .. point3, spot0 .. spot3, directional0 .. directional3:
//                            one of default|light_volumes|raymarch|analytic (per-light override)
class LightVolumesModule final : public render::RenderModule, public render::ParameterSet {
 public:
  explicit LightVolumesModule(const LightVolumesModuleDesc& desc = {});
  ~LightVolumesModule() override;

  [[nodiscard]] std::string_view name() const override { return "light-volumes"; }
  Status init(render::ModuleContext& ctx) override;
  [[nodiscard]] render::StageMask stages() const override {
    return render::stage_bit(render::Stage::surfaces) | render::stage_bit(render::Stage::media);
  }
  Status add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                    render::Stage stage) override;
  render::ParameterSet* parameters() override { return this; }

  [[nodiscard]] std::vector<render::ParameterInfo> parameter_infos() const override;
  [[nodiscard]] std::string parameter_value(std::string_view name) const override;
  Status set_parameter(std::string_view name, std::string_view value) override;

  [[nodiscard]] const LightVolumesModuleDesc& desc() const { return desc_; }

 private:
  struct Gpu;
  Status ensure_table(render::ModuleContext& ctx, double g);

  LightVolumesModuleDesc desc_;
  std::unique_ptr<Gpu> gpu_;
};

}  // namespace brume::light_volumes

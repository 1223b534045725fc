// TranslucentBrdfModule: Wang et al.'s BRDF-based subsurface scattering of translucent surfaces in the frame.
//
// Stage::surfaces, after the core's scene-lighting, deferred passes over the G-buffer's
// translucent pixels (surface id 2 + i, material i of GpuScene::translucent_materials()):
//   translucent-brdf-irradiance   E_t, the light transmitted into the medium (every frame light, shadowed, + sky)
//   translucent-brdf-single       Lss (Eq. 7/9) from the Phong result, gathered over the dipole samples
//   translucent-brdf-multiple     Lsm, the dipole over image-space neighbours of E_t (importance or naive)
//   translucent-brdf-thickness    the translucent meshes' back faces (front faces culled) in a depth target
//   translucent-brdf-transmission Lcr (lcr_term) from the lights behind, through the thickness d
//   translucent-brdf-compose      SceneColor <- lambda1 SceneColor + lambda2 (lambda_s Lss + lambda_m Lsm) + lambda3 Lcr
// (thickness and transmission only while lambda3 > 0 or a view shows them)
// on the pixels it owns: translucent and not inside any LpvVolume box (those are SSLPV's). A frame
// without a draw of a translucent primitive gets no pass. The null device runs each pass as its
// CPU kernel (bit-identical for every thread count); GL runs the GLSL (shaders/).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "brume/render/render_module.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/translucent_brdf/brdf_sss_terms.hpp"
#include "translucent_brdf_constants.h"

namespace brume::translucent_brdf {

enum class GatherMode : int { importance = BRUME_TBRDF_GATHER_IMPORTANCE, naive = BRUME_TBRDF_GATHER_NAIVE };
enum class DebugView : int {
  full = BRUME_TBRDF_VIEW_FULL,
  phong = BRUME_TBRDF_VIEW_PHONG,
  single = BRUME_TBRDF_VIEW_SINGLE,
  multiple = BRUME_TBRDF_VIEW_MULTIPLE,
  irradiance = BRUME_TBRDF_VIEW_IRRADIANCE,
  transmission = BRUME_TBRDF_VIEW_TRANSMISSION,  // Lcr
  thickness = BRUME_TBRDF_VIEW_THICKNESS,        // d in cm (BRUME_TBRDF_THICKNESS_VIEW_PER_M)
};

struct TranslucentBrdfSettings {
  int samples = BRUME_TBRDF_DEFAULT_SAMPLES;  // gather samples per channel, 1..BRUME_TBRDF_MAX_SAMPLES
  BrdfSssWeights weights{};
  DebugView view = DebugView::full;
  GatherMode gather = GatherMode::importance;
  int naive_radius_px = BRUME_TBRDF_DEFAULT_NAIVE_RADIUS_PX;  // 1..BRUME_TBRDF_MAX_NAIVE_RADIUS_PX
  // The frame's Sky lights the translucent surfaces' irradiance as the paper's cube light box (six
  // area lights of each face's mean sky radiance, cube_light_box.hpp); off: the sky's closed form.
  // No effect without a Sky.
  bool cube_light_box = true;
  // Empty: each material's own coefficients; else a preset name (brume/scene/translucent_presets.hpp) whose
  // sigma_a, sigma_s' and eta replace those of every translucent material.
  std::string preset;
};

// Parameters (render::ParameterSet), prefixed "translucent-brdf.": samples, lambda1, lambda2, lambda3,
// lambda_s, lambda_m, debug_view (full|phong|single|multiple|irradiance|lcr|thickness), gather (importance|naive),
// naive_radius_px, cube-light-box (true|false), preset (scene|<preset name>).
class TranslucentBrdfModule final : public render::RenderModule, public render::ParameterSet {
 public:
  explicit TranslucentBrdfModule(const TranslucentBrdfSettings& settings = {});
  ~TranslucentBrdfModule() override;

  [[nodiscard]] std::string_view name() const override { return "translucent-brdf"; }
  Status init(render::ModuleContext& ctx) override;
  Status extract(const ecs::Registry& registry, const render::FrameView& view) override;
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::surfaces); }
  Status add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                    render::Stage stage) override;
  render::ParameterSet* parameters() override { return this; }

  [[nodiscard]] std::vector<render::ParameterInfo> parameter_infos() const override;
  [[nodiscard]] std::string parameter_value(std::string_view name) const override;
  Status set_parameter(std::string_view name, std::string_view value) override;

  [[nodiscard]] const TranslucentBrdfSettings& settings() const { return settings_; }
  // Validated like set_parameter (an error names the field and leaves the settings as they were).
  Status set_settings(const TranslucentBrdfSettings& settings);

 private:
  struct Gpu;
  TranslucentBrdfSettings settings_;
  std::vector<scene::LpvVolume> lpv_volumes_;
  std::unique_ptr<Gpu> gpu_;
};

}  // namespace brume::translucent_brdf

// AirlightModule: technique 1 in the frame: tables at init, two deferred passes per frame.
//
// The pixel of Hong et al. Eq. 2, L = e^{−κt d_vp} (Lp,d + albedo Lp,a) + albedo La, composed in the
// frame's order (engine/render/README.md): the core's scene-lighting writes Lp,d (attenuated light to
// surface) into SceneColor; in the surfaces stage `airlight-surface` adds albedo Lp,a (J tables); in
// the media stage `airlight-resolve` writes e^{−κt d_vp} SceneColor + albedo La (H tables) as the new
// SceneColor, and publishes the tables as AirlightLuts (for the light-volume technique, which needs
// the same antiderivative per light). κt and g change between
// frames at no cost in `legendre` mode; `exact` mode rebuilds its tables when g changes. On the
// null device the pass runs its CPU twin (the module's float table path), so null frames have pixels.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "airlight_constants.h"
#include "brume/airlight/airlight_params.hpp"
#include "brume/graph/resource_handle.hpp"
#include "brume/render/module_parameters.hpp"
#include "brume/render/render_module.hpp"

namespace brume::airlight {

// Blackboard entry, added before the media stage by a module that adds the in-scatter of every
// shadowed light itself (light volumes): airlight-resolve and airlight-raymarch then leave point
// lights with a shadow map out of La, so no light is counted twice.
struct AirlightShadowedLightsExcluded {
  static constexpr std::string_view kBlackboardName = "airlight-shadowed-lights-excluded";
};

// Blackboard entry: the tables as graph textures (imported, read-only).
struct AirlightLuts {
  static constexpr std::string_view kBlackboardName = "airlight-luts";
  graph::TextureHandle h_lo, h_hi;  // 2-D RGBA32F: G_0..3, G_4..7 (exact mode: h_lo = HG(g), isotropic)
  graph::TextureHandle j_lo, j_hi;  // 3-D RGBA32F
  bool exact = false;
};

// analytic: Hong et al.'s tables (the technique). raymarch: the midpoint rule along each ray with
// `raymarch_samples` samples and the exact HG phase, the reference it is measured against.
enum class AirlightMethod { analytic, raymarch };

inline constexpr int kMinRaymarchSamples = 1;
inline constexpr int kMaxRaymarchSamples = 4096;

struct AirlightModuleDesc {
  AirlightMethod method = AirlightMethod::analytic;
  int raymarch_samples = 64;  // kMinRaymarchSamples .. kMaxRaymarchSamples
  int h_size_a = BRUME_AIRLIGHT_H_SIZE_A;
  int h_size_b = BRUME_AIRLIGHT_H_SIZE_B;
  int j_size_a = BRUME_AIRLIGHT_J_SIZE_A;
  int j_size_b = BRUME_AIRLIGHT_J_SIZE_B;
  int j_layers = BRUME_AIRLIGHT_J_LAYERS;
  // W/(m^2 sr): airlight-resolve leaves a point light out of a pixel's La where its in-scatter along
  // the view ray is bounded below this in every channel (inscatter_cull.hpp), so a pixel loses at
  // most (lights left out) x cutoff. The lights it walks are the core's tile list, culled with the
  // core's own media cutoff (LightCullDesc, 1e-5): below that, the core's is the one that holds.
  // 0: every point light of the frame, no tile list (the uncut sum). In [0, kMaxInscatterCutoff].
  float inscatter_cutoff_w_per_m2_sr = 1e-5f;
};

inline constexpr float kMaxInscatterCutoff = 1.0f;

// The weights (2k+1) g^k for k = 0..7, zero above `order` (the CPU side of the paper's Sec. 3.4).
[[nodiscard]] std::array<float, 8> legendre_weights(double g, int order);

// Parameters (render::ParameterSet), the ones the sandbox panel shows:
//   airlight.method            choice analytic | raymarch
//   airlight.raymarch_samples  integer in [1, 4096] (used by raymarch)
//   airlight.debug_view        choice full | airlight-only (La alone: what the fog itself adds)
//   airlight.inscatter_cutoff  number in [0, 1] W/(m^2 sr) (AirlightModuleDesc::inscatter_cutoff_w_per_m2_sr)
// The table sizes are fixed at init (building the tables takes about a second) and not listed.
class AirlightModule final : public render::RenderModule, public render::ParameterSet {
 public:
  explicit AirlightModule(const AirlightModuleDesc& desc = {});
  ~AirlightModule() override;

  [[nodiscard]] std::string_view name() const override { return "airlight"; }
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

  // Seconds the last table build took (Legendre at init; exact when g changed).
  [[nodiscard]] double last_table_build_s() const { return last_build_s_; }

  // Switches between the analytic pass and the ray-marching reference (takes effect next frame);
  // samples are clamped to [kMinRaymarchSamples, kMaxRaymarchSamples].
  void set_method(AirlightMethod method, int raymarch_samples);
  // Debug view: La alone (no surface radiance, no emission): what the fog itself adds.
  void set_airlight_only(bool on) { airlight_only_ = on; }
  [[nodiscard]] bool airlight_only() const { return airlight_only_; }
  [[nodiscard]] const AirlightModuleDesc& desc() const { return desc_; }

 private:
  struct Gpu;
  Status ensure_exact_tables(render::ModuleContext& ctx, double g);
  Status create_pass(render::ModuleContext& ctx);

  AirlightModuleDesc desc_;
  std::unique_ptr<Gpu> gpu_;
  double last_build_s_ = 0.0;
  bool airlight_only_ = false;
};

}  // namespace brume::airlight

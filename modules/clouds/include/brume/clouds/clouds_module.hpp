// CloudsModule: technique 4 in the frame: the bake when the cloud or its light changes (on the job
// system), the per-frame final gather `clouds-gather` in the clouds stage.
//
// extract() reads the scene's first CloudVolume and its DensityGrid (a scene::DensityGrid component
// on the volume's entity, else CloudsModuleDesc::density_grids(volume.density_grid)), the frame's
// first DirectionalLight (the sun; none: no sun) and the Sky. When any of them differs from what
// the current bake was made with, a new bake (bake_cloud_frame: the three colour channels, one
// incident walk, one multigrid solve each) is submitted to the job system; its progress is
// readable at any time. **Until the first bake finishes the module draws nothing** (no pass is
// added: the frame is the one without the cloud); after a change the previous bake is drawn until
// the new one is ready, so the cloud never disappears while it re-bakes. A change while a bake
// runs is baked after it (bakes are not cancelled).
//
// clouds-gather composes over SceneColor by depth: SceneColor <- T_cloud SceneColor +
// e^{-kt s} L_cloud, the march stopped at the pixel's scene depth, with s the distance at which
// the view ray enters the cloud's box and kt the FrameView's medium (when a media-stage module ran:
// the fog the media stage put between the eye and everything behind it). engine/render/README.md
// says what this leaves out. On the null device the pass runs its CPU twin (gather_ray, the same
// march in double), bit-identical for every thread count.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "brume/clouds/cloud_bake.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/clouds_frame_bake.hpp"
#include "brume/render/module_parameters.hpp"
#include "brume/render/render_module.hpp"

namespace brume::scene {
struct DensityGrid;
}

namespace brume::clouds {

enum class CloudsView : std::uint8_t { full, single_scattering, diffusion };

struct CloudsModuleDesc {
  // The grid of a CloudVolume whose entity has no scene::DensityGrid component (a host passes its
  // SceneData::grids here); empty, or nullptr returned: that volume is not drawn (warned once).
  std::function<const scene::DensityGrid*(std::int32_t index)> density_grids;
  CloudBakeSettings bake{};                // bake.progress is the module's own
  std::uint32_t substeps = 4;              // of the gather, [1, 64]
  CloudsView view = CloudsView::full;
  // Called on the baking thread as a bake advances (stage, fraction of the whole bake).
  CloudsBakeProgress on_progress;
};

struct CloudsBakeState {
  bool baking = false;          // a bake is in flight
  double fraction = 0.0;        // of the bake in flight (1 when none)
  std::uint64_t bakes_done = 0; // finished bakes since init
  bool have_bake = false;       // something to draw
  CloudsBakeReport last;        // of the bake drawn
  std::string last_error;       // of the last failed bake, empty when none failed
};

// Parameters (render::ParameterSet):
//   clouds.view            choice full | single-scattering | diffusion (the gather's terms)
//   clouds.substeps        integer in [1, 64]
//   clouds.rays_per_voxel  number in [1.5, 8] (the incident walk's lattice; a change re-bakes)
class CloudsModule final : public render::RenderModule, public render::ParameterSet {
 public:
  explicit CloudsModule(CloudsModuleDesc desc = {});
  ~CloudsModule() override;

  [[nodiscard]] std::string_view name() const override { return "clouds"; }
  Status init(render::ModuleContext& ctx) override;
  Status extract(const ecs::Registry& registry, const render::FrameView& view) override;
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::clouds); }
  Status add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                    render::Stage stage) override;
  render::ParameterSet* parameters() override { return this; }

  [[nodiscard]] std::vector<render::ParameterInfo> parameter_infos() const override;
  [[nodiscard]] std::string parameter_value(std::string_view name) const override;
  Status set_parameter(std::string_view name, std::string_view value) override;

  [[nodiscard]] CloudsBakeState bake_state() const;
  // Blocks until the bake in flight (if any) finished; the next frame draws it.
  void wait_for_bake();
  // The bake the frame draws (nullptr before the first one).
  [[nodiscard]] std::shared_ptr<const CloudsFrameBake> current_bake() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace brume::clouds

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
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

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
  // The low-density segments (the paper's border correction) in clouds-gather, from a cube field
  // built with each bake (cloud_cube_field.hpp); a change re-bakes.
  bool low_density = true;
  CubeFieldSettings cube_field{};
  // Called on the baking thread as a bake advances (stage, fraction of the whole bake).
  CloudsBakeProgress on_progress;
};

// One finished bake as the module saw it: what started it, the bake's own report and the upload
// of its textures (the bake's last stage, on the render thread, when a frame first draws it).
struct CloudsBakeRecord {
  std::uint64_t started_frame = 0;  // FrameView::frame of the frame that submitted it
  std::optional<std::uint64_t> shown_frame;  // the frame that uploaded and first drew it (absent: failed or never drawn)
  // What differed from the bake before it, comma-separated ("first bake", "sun direction",
  // "sun irradiance", "sky", "cloud box", "density grid", "extinction", "albedo", "g",
  // "rays per voxel", "clear-air iterations", "solver tolerance").
  std::string trigger;
  CloudsBakeReport report;
  double cube_field_ms = 0.0;  // the low-density segments' cube field, after bake_cloud_frame (0 when off)
  double bake_ms = 0.0;        // the whole job on the job system: report.total_ms + cube_field_ms + a little
  double upload_ms = 0.0;
  std::string error;  // empty when the bake succeeded
};

struct CloudsBakeState {
  bool baking = false;          // a bake is in flight
  double fraction = 0.0;        // of the bake in flight (1 when none)
  std::string stage;            // of the bake in flight ("incident", "solve", "clear-air", "cube-field"), empty when none
  bool finished = false;        // the bake in flight has finished (the next frame takes it)
  std::uint64_t bakes_done = 0; // finished bakes since init
  bool have_bake = false;       // something to draw
  CloudsBakeReport last;        // of the bake drawn
  std::string last_error;       // of the last failed bake, empty when none failed
};

// Parameters (render::ParameterSet); those marked * change the bake, so a change re-bakes (the
// old bake stays drawn until the new one is ready):
//   clouds.view                   choice full | single-scattering | diffusion (the gather's terms)
//   clouds.substeps               integer in [1, 64]
//   clouds.rays_per_voxel       * number in [1.5, 8] (the incident walk's lattice)
//   clouds.sun                  * choice scene | angles: the frame's sun direction, or the two below
//   clouds.sun_azimuth_deg      * number in [0, 360]: towards the sun (cos e sin az, sin e, cos e cos az), y up
//   clouds.sun_elevation_deg    * number in [0.5, 90]; setting either angle sets clouds.sun to angles
//   clouds.density_scale        * number in [0.05, 20]: times the CloudVolume's extinction
//   clouds.albedo, clouds.g     * numbers in [0, 1] and [-0.9, 0.95]: replace the CloudVolume's
//   clouds.clear_air_iterations * integer in [0, 2]
//   clouds.tolerance            * number in [1e-10, 1e-3]: the multigrid's relative residual
//   clouds.low_density          * boolean: the low-density segments (a cube field with the bake)
// Until clouds.albedo / clouds.g are set they read back as the scene's CloudVolume's values (and
// the sun angles as the frame's sun); an override stays until the module is destroyed.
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
  // Every bake finished since init, oldest first (the last 256).
  [[nodiscard]] std::vector<CloudsBakeRecord> bake_records() const;
  // With clouds.sun = angles: the direction the sunlight travels (unit, y up), which a host should
  // also give its scene's sun so the rest of the frame agrees with the cloud; else empty.
  [[nodiscard]] std::optional<glm::dvec3> sun_travel_override() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace brume::clouds

// SslpvModule: technique 3 in the frame (Børlum et al. 2011), four passes in the surfaces stage.
//
//   sslpv-rsm        per face of each light reaching the lit objects: a reflective shadow map of the
//                    frame's draws (world position, outward normal + eta, INCOMING flux per texel,
//                    Phi = I dw); opaque draws only occlude
//   sslpv-inject     compute: each texel a virtual point light on 2-band SH, into the grid's g_0
//   sslpv-propagate  compute: `steps` gathers (ping-pong in one storage buffer), the accumulation
//                    from step `skip` on, then the accumulation into three rgba32f 3-D textures
//   sslpv-render     deferred, add_to_scene_color: the subsurface radiance of the translucent pixels
//                    inside the grid (the ownership rule of engine/render/README.md)
// On the null device each pass runs its CPU twin (sslpv_kernels.cpp, on the module's CPU core:
// propagate_cells, the float texel math), so null frames are bit-identical for every thread count.
//
// The grid: the frame's first LpvVolume, with fixed bounds (the component's box). Cells are cubes
// of the largest per-axis width extent_i / resolution_i, from bounds_min_m (the grid may reach past
// bounds_max_m on the other axes). The medium is homogeneous: the TranslucentMaterial of the first
// translucent draw that meets the grid, with band 0 x exp(-sigma_a dx) and band 1 x exp(-sigma_a dx)
// exp(-sigma_s' dx) (reduced scattering is isotropic: LpvMedium with sigma_t = sigma_a,
// s = 1 - exp(-sigma_s' dx), g = 0). The RSM faces cover the translucent draws' world box inside the
// grid: one perspective face per point or spot light outside it (aimed at the box's bounding
// sphere), six 90-degree faces for one inside it, one orthographic face per directional light. At
// most SSLPV_MAX_FACES faces: lights beyond are left out (logged). No LpvVolume, no translucent draw
// in it, no light reaching it, or sslpv.enabled off: no passes at all.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brume/graph/resource_handle.hpp"
#include "brume/render/module_parameters.hpp"
#include "brume/render/render_module.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/sslpv/lpv_grid.hpp"
#include "brume/sslpv/sslpv_blocks.hpp"

namespace brume::sslpv {

// Blackboard entry: the frame's reflective shadow maps (2-D arrays, one layer per face, rgba32f):
// position xyz (w 1 translucent, 0 opaque), outward normal xyz + eta, incoming flux rgb in W.
struct SslpvRsmMaps {
  static constexpr std::string_view kBlackboardName = "sslpv-rsm";
  graph::TextureHandle position, normal, flux;
};

// What the last frame's passes ran with (for tests and the sandbox's overlay).
struct SslpvFrameInfo {
  bool active = false;  // the passes were added
  GridDims dims{};
  glm::vec3 origin_m{0.0f};
  float cell_m = 0.0f;
  std::uint32_t faces = 0, steps = 0, skip = 0, rsm_texels = 0;
  std::vector<RsmFaceBlock> face_blocks;
};

// Parameters (render::ParameterSet):
//   sslpv.enabled         boolean
//   sslpv.steps           integer in [0, 256]: propagation steps, 0 = the LpvVolume's propagation_iterations
//   sslpv.skip            integer in [0, 16]: the first grids left out of the accumulation (the paper: 2)
//   sslpv.resolution      integer in [0, 128]: cells per axis, 0 = the LpvVolume's resolution
//   sslpv.rsm_resolution  integer in [16, 512]: texels per side of each RSM face
//   sslpv.exit_readout    choice hemisphere | crossing: the exit radiance from the accumulated intensity
//                         over the outward hemisphere (the paper) or from the light crossing a cell face
//                         toward the normal (crossing_scales, lpv_propagator.hpp)
//   sslpv.debug_view      choice full | grid | cells | flux | sh_lobes, on every surface inside the grid:
//                         grid adds the accumulated cell's exit factor K / dx^2 (no Fresnel); the others
//                         replace the surface's colour (sslpv-debug, sslpv_debug.frag): a colour per
//                         cell, the accumulated flux, the band-1 direction
class SslpvModule final : public render::RenderModule, public render::ParameterSet {
 public:
  SslpvModule();
  ~SslpvModule() override;

  [[nodiscard]] std::string_view name() const override { return "sslpv"; }
  Status init(render::ModuleContext& ctx) override;
  Status extract(const ecs::Registry& registry, const render::FrameView& view) override;
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::surfaces); }
  Status add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                    render::Stage stage) override;
  render::ParameterSet* parameters() override { return this; }

  [[nodiscard]] std::vector<render::ParameterInfo> parameter_infos() const override;
  [[nodiscard]] std::string parameter_value(std::string_view name) const override;
  Status set_parameter(std::string_view name, std::string_view value) override;

  [[nodiscard]] const SslpvFrameInfo& last_frame() const { return info_; }
  // The grid storage buffer (layout in sslpv_layout.h), valid once a frame was active.
  [[nodiscard]] rhi::BufferHandle grid_buffer() const;
  // The array base of the last frame's final grid g_steps (SSLPV_GRID_A or SSLPV_GRID_B).
  [[nodiscard]] std::uint32_t current_grid_base() const { return info_.steps % 2 == 0 ? SSLPV_GRID_A : SSLPV_GRID_B; }

 private:
  struct Gpu;
  Status ensure_grid(render::ModuleContext& ctx, GridDims d);

  std::unique_ptr<Gpu> gpu_;
  std::optional<scene::LpvVolume> volume_;
  bool enabled_ = true;
  int steps_ = 0;
  int skip_ = 2;
  int resolution_ = 0;
  int rsm_resolution_ = 64;
  int debug_view_ = 0;  // index into sslpv.debug_view's choices
  bool remove_exiting_ = true;
  bool crossing_readout_ = false;
  SslpvFrameInfo info_;
};

}  // namespace brume::sslpv

// The cloud's bake for the frame: the three colour channels of CloudsModule's gather, baked in one
// incident-radiance walk, and the per-voxel texels the clouds-gather pass samples.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_bake.hpp"
#include "brume/clouds/cloud_cube_field.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"

namespace brume::jobs {
class JobSystem;
}

namespace brume::clouds {

// Texels per voxel of the gather's 3-D textures, five rgba32f textures interleaved:
//   0: (kappa, T_s, dense, 0)  1: (I0 r, g, b, 0)  2..4: (R0, R1 xyz) of channel r, g, b
inline constexpr int kFrameTexelFloats = 20;
inline constexpr int kFrameTextures = 5;

// What one bake did and what each stage cost. The stages are disjoint intervals of the bake's
// wall time: incident + assemble + solve + clear_air <= total (upload is the module's, after it).
struct CloudsBakeReport {
  std::array<std::uint32_t, 3> size{0, 0, 0};    // voxels
  double incident_ms = 0.0;                       // the shared walk of the three channels
  double assemble_ms = 0.0, solve_ms = 0.0;       // summed over the channels (first solves)
  double clear_air_ms = 0.0;                      // the joint iterations: cubes once, re-solves of every channel
  double total_ms = 0.0;                          // the whole bake_cloud_frame call
  std::uint32_t clear_air_iterations = 0;
  std::size_t border_voxels = 0;                  // of the clear-air iterations (0 without)
  std::array<std::uint32_t, 3> cycles{0, 0, 0};   // multigrid cycles per channel (of the final solve)
  std::array<double, 3> residual{0.0, 0.0, 0.0};  // the last relative residual per channel
  // Per channel: the final solve's relative residual before the first and after every cycle.
  std::array<std::vector<double>, 3> residual_history;
  // Per channel: the cycles of each clear-air re-solve, in order.
  std::array<std::vector<std::uint32_t>, 3> clear_air_cycles;
};

// One bake of the frame's cloud: the medium, the lighting per channel (0 r, 1 g, 2 b) and the bakes.
struct CloudsFrameBake {
  CloudMedium medium;
  std::array<CloudLighting, 3> lighting;
  std::array<CloudBake, 3> channels;
  CloudsBakeReport report;
  // The low-density segments' viewing cubes (empty when the frame does not draw the segments;
  // built after bake_cloud_frame by the module, its time in cube_field.build_ms).
  CubeField cube_field;

  // The gather's view of the three channels (valid while this object lives).
  [[nodiscard]] GatherFields fields() const;
  // kFrameTexelFloats floats per voxel, x fastest (the layout above).
  [[nodiscard]] std::vector<float> texels() const;
};

// progress(stage, fraction of the whole bake in [0, 1], non-decreasing): "incident" while the
// directions are walked (0 .. 0.85), "solve" per channel (.. 1), or with clear-air iterations
// "incident" (0 .. 0.3), "solve" per channel, then "clear-air" for all channels at once (.. 1). Called on the baking thread.
using CloudsBakeProgress = std::function<void(std::string_view stage, double fraction)>;

// The channels' lighting must share sun_travel and up (one walk for the three); s.clear_air_iterations
// re-solve each channel with its own clear-air light (iterate_clear_air_channels: one set of cubes for the three). Errors: those of
// compute_incident_radiance_channels, bake_cloud_from_incident and iterate_clear_air_channels. Bit-identical for every
// thread count of `jobs` (null: serial).
[[nodiscard]] Result<CloudsFrameBake> bake_cloud_frame(const CloudMedium& m, const std::array<CloudLighting, 3>& lighting,
                                                       const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                                       const CloudsBakeProgress& progress = {});

}  // namespace brume::clouds

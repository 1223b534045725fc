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

struct CloudsBakeReport {
  std::array<std::uint32_t, 3> size{0, 0, 0};    // voxels
  double incident_ms = 0.0;                       // the shared walk of the three channels
  double assemble_ms = 0.0, solve_ms = 0.0;       // summed over the channels
  double total_ms = 0.0;
  std::array<std::uint32_t, 3> cycles{0, 0, 0};   // multigrid cycles per channel
  std::array<double, 3> residual{0.0, 0.0, 0.0};  // the last relative residual per channel
};

// One bake of the frame's cloud: the medium, the lighting per channel (0 r, 1 g, 2 b) and the bakes.
struct CloudsFrameBake {
  CloudMedium medium;
  std::array<CloudLighting, 3> lighting;
  std::array<CloudBake, 3> channels;
  CloudsBakeReport report;

  // The gather's view of the three channels (valid while this object lives).
  [[nodiscard]] GatherFields fields() const;
  // kFrameTexelFloats floats per voxel, x fastest (the layout above).
  [[nodiscard]] std::vector<float> texels() const;
};

// progress(stage, fraction of the whole bake in [0, 1], non-decreasing): "incident" while the
// directions are walked (0 .. 0.85), "solve" per channel (.. 1). Called on the baking thread.
using CloudsBakeProgress = std::function<void(std::string_view stage, double fraction)>;

// The channels' lighting must share sun_travel and up (one walk for the three). Errors: those of
// compute_incident_radiance_channels and bake_cloud_from_incident. Bit-identical for every
// thread count of `jobs` (null: serial).
[[nodiscard]] Result<CloudsFrameBake> bake_cloud_frame(const CloudMedium& m, const std::array<CloudLighting, 3>& lighting,
                                                       const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                                       const CloudsBakeProgress& progress = {});

}  // namespace brume::clouds

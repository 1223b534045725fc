// Viewing cubes (Max et al. 2004, steps 4 and 5): the baked cloud and the sky rendered onto the 96
// direction bins around a point, for the clear-air iteration (at empty voxels next to full ones)
// and for the gather's low-density segments (cloud_low_density.hpp's ViewingCube).
//
// Bin j holds the mean radiance arriving at the point TRAVELLING along the bin's directions, so it
// is seen looking the opposite way: per subcell (n x n per bin, exact solid angles) the gather's
// own march (gather_ray) from the point looking along -w, plus the sky behind times the ray's
// transmittance, averaged with the subcells' solid angles. The paper renders 64 x 64 pixels per
// cube face (16 x 16 per bin); subcells = 16 is that, 2 (the default) a quick look.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_low_density.hpp"

namespace brume::clouds {

struct ViewingCubeSettings {
  int subcells = 2;        // per bin side, 1..16
  GatherSettings gather{};  // what the cube's rays add up (sky_background: the sky behind them)
};

// Channel 0 of the fields; l gives the sky behind. Errors: subcells outside 1..16, the gather
// settings, a point that is not finite, fields without a medium.
[[nodiscard]] Result<ViewingCube> render_viewing_cube(const GatherFields& f, const CloudLighting& l, const glm::dvec3& point,
                                                      const ViewingCubeSettings& s = {});

// Every channel of the fields at once (f.channel_count of them; the cube's rays march all channels
// together), lighting[c] the sky behind channel c (at least channel_count entries). Channel 0 is
// render_viewing_cube's cube bit for bit.
[[nodiscard]] Result<std::array<ViewingCube, 3>> render_viewing_cube_channels(const GatherFields& f,
                                                                             std::span<const CloudLighting> lighting,
                                                                             const glm::dvec3& point,
                                                                             const ViewingCubeSettings& s = {});

}  // namespace brume::clouds

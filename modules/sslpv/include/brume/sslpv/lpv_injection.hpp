// Injection: each RSM texel becomes a virtual point light just inside the surface, added to the
// SH of the grid cell that holds its position.
#pragma once

#include <cstdint>
#include <span>

#include "brume/base/error.hpp"
#include "brume/sslpv/lpv_grid.hpp"
#include "brume/sslpv/sh2.hpp"

namespace brume::sslpv {

// One texel of a point light's RSM: where the light meets the surface, its outward unit normal and
// the INCOMING flux through the texel, Phi_p = I dw_p (rsm_solid_angle.hpp).
struct RsmTexel {
  Dir3 position;
  Dir3 normal;
  double flux = 0.0;
};

// Cell (i, j, k) covers origin + cell_size * [i, i+1) x [j, j+1) x [k, k+1).
struct GridPlacement {
  Dir3 origin;
  double cell_size = 1.0;
};

struct InjectionStats {
  std::uint32_t injected = 0;
  std::uint32_t outside_grid = 0;  // the texel's position lies in no cell
  std::uint32_t facing_away = 0;   // the light reaches the texel from behind its surface
};

// Adds (1/pi) T(w_p) Phi_p max(0, w_t.w) for each texel, w_p the direction from the light to the
// texel, w_t its refraction (Snell) and T the unpolarised Fresnel transmittance, eta the object's
// relative index. Texels are added in order (deterministic). Fails, leaving the grid untouched, on a
// non-finite texel, a normal that is not unit to 1e-3, eta <= 0 or a bad placement.
[[nodiscard]] Result<InjectionStats> inject_point_light(LpvGrid& grid, GridPlacement placement, Dir3 light_position,
                                                        double eta, std::span<const RsmTexel> texels);

}  // namespace brume::sslpv

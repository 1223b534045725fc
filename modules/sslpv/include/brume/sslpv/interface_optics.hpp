// Light crossing the object's surface: Snell refraction and the exact unpolarised Fresnel
// transmittance, for a smooth dielectric interface.
//
// eta = n_inside / n_outside (1.3 .. 1.6 for skin, jade, milk seen from air; below 1 from inside).
#pragma once

#include <optional>

#include "brume/sslpv/sh2.hpp"

namespace brume::sslpv {

// T = 1 - (Rs + Rp) / 2 for light arriving at cos_i = cos(angle to the normal) in [0, 1];
// 0 under total internal reflection. eta > 0.
[[nodiscard]] double fresnel_transmittance(double cos_i, double eta);

// The refracted direction for light travelling along unit d onto a surface with unit outward
// normal n (d.n < 0: arriving from outside); nullopt under total internal reflection.
[[nodiscard]] std::optional<Dir3> refract(Dir3 d, Dir3 n, double eta);

// SH of the virtual point light of one RSM texel: intensity (1/pi) T Phi max(0, wt.w) about the
// refracted direction wt. Its total flux is T Phi (sh2_flux).
[[nodiscard]] Sh2 vpl_sh(double flux, double transmittance, Dir3 wt);

}  // namespace brume::sslpv

// Sun et al.'s special function F(u, v) = ∫_0^v exp(−u tan ξ) dξ in double, and its scaled difference.
//
// F has no elementary closed form; both are evaluated by adaptive Gauss–Kronrod (brume::math) to
// ~1e-13 relative, for u >= 0 and 0 <= v <= π/2 (F(u, π/2) is finite for u > 0, = π/2 at u = 0).
#pragma once

namespace brume::light_volumes {

// F(u, v), the plain integral (what tables and the paper's formulas hold).
[[nodiscard]] double sun_f(double u, double v);

// ∫_{v0}^{v0+dv} exp(−u (tan ξ − tan v0)) dξ = e^{u tan v0} [F(u, v0 + dv) − F(u, v0)], computed
// directly: no cancellation of the two F, no overflow of e^{u tan v0}. The light-behind-the-viewer
// regime, where F(u, v1) − F(u, v0) cancels to 1e-7 of its terms (reference README item 4), keeps
// its full relative precision. dv may be given separately because it is computed from one atan2
// where v0 + dv would round. Requires 0 <= v0, dv >= 0, v0 + dv <= π/2 (within rounding).
[[nodiscard]] double sun_f_scaled_difference(double u, double v0, double dv);

}  // namespace brume::light_volumes

// CPU reference of the airlight La (double, no tables): Hong et al.'s Eq. 3–5 / 14 evaluated by quadrature.
#pragma once

#include "brume/airlight/airlight_ray.hpp"

namespace brume::airlight {

// La = (κt I0 / h) ∫_{θ0}^{θd} e^{−κt t − C1 tan ξ} p(θ + π/2) dθ, C1 = κt h, i.e. C0 [H(C1, θd) − H(C1, θ0)]
// of Eq. 5 with the prefactor e^{−κt t} moved into the exponent (e^{−κt t − C1 tan ξ} =
// e^{−κt dsv} e^{−C1 (tan ξ − tan(γ/2))}, never above e^{−κt dsv}), so the light-behind-the-viewer
// regime (reference README item 4) has no cancellation. Adaptive Gauss–Kronrod, ~1e-10 relative.
// kt = 0 gives 0 (no medium, no airlight). Always finite.
[[nodiscard]] double airlight_exact(const AirlightRay& ray, const AirlightPhase& phase);

// The same integral with a fixed Gauss–Legendre rule (BRUME_AIRLIGHT_FALLBACK_NODES) in s, where
// w = tan ξ = w0 − ln(1 − s (1 − e^{−C1 Δw})) / C1 makes e^{−C1 (w − w0)} uniform:
//   La = 2 I0 κt e^{−κt dsv} / h · ∫_{w0}^{w1} e^{−C1 (w − w0)} p(2 atan w) / (1 + w²) dw.
// Fixed cost and float-friendly: it is what the tabulated path and the shader use where the table
// difference cancels. Accurate where the integrand has no peak inside the ray (light behind the
// viewer or beyond the ray's end), which is where it is used.
[[nodiscard]] double airlight_fallback(const AirlightRay& ray, const AirlightPhase& phase);

}  // namespace brume::airlight

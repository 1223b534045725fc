// CPU reference of the airlight La (double, no tables): Hong et al.'s Eq. 3–5 / 14 evaluated by quadrature.
#pragma once

#include "brume/airlight/airlight_ray.hpp"

namespace brume::airlight {

struct AirlightExact {
  double value = 0.0;      // La (W/sr/m², per unit I0 units); +inf when the light lies on the ray segment
  double abs_error = 0.0;  // the quadrature's error estimate (0 for the closed forms)
  bool converged = false;  // the adaptive quadrature met its tolerance within max_intervals
};

// La = (κt I0 / h) ∫_{θ0}^{θd} e^{−κt t − C1 tan ξ} p(θ + π/2) dθ, C1 = κt h, i.e. C0 [H(C1, θd) − H(C1, θ0)]
// of Eq. 5 with the prefactor e^{−κt t} moved into the exponent (e^{−κt t − C1 tan ξ} =
// e^{−κt dsv} e^{−C1 (tan ξ − tan(γ/2))}, never above e^{−κt dsv}), so the light-behind-the-viewer
// regime (reference README item 4) has no cancellation. Adaptive Gauss–Kronrod, ~1e-10 relative.
// The light is a true point: no regularisation. The integral is finite for every h > 0 (it grows
// like 1/h as the ray passes closer), computed in the offset s = θ − θ0 so that rays a hair from
// the axis keep full precision. On the axis (sin γ <= 1e-15) it is the closed form: γ = 0 with
// D < dsv (θ = 0 everywhere), γ = π (θ = π, an E2 exponential integral). A light on the segment
// (γ = 0 and D >= dsv, or the viewer at the light, dsv = 0) gives +inf. γ outside [0, π] by
// rounding is clamped. kt = 0 gives 0 (no medium, no airlight).
[[nodiscard]] AirlightExact airlight_exact_detail(const AirlightRay& ray, const AirlightPhase& phase,
                                                  int max_intervals = 2000);
// The value of airlight_exact_detail; NaN if the quadrature did not converge (never a silent
// unconverged number).
[[nodiscard]] double airlight_exact(const AirlightRay& ray, const AirlightPhase& phase);

// The frame paths' fallback in double, with their regularisation (h >= BRUME_AIRLIGHT_MIN_DISTANCE):
// the same integral with a fixed Gauss–Legendre rule (BRUME_AIRLIGHT_FALLBACK_NODES) in ξ, or in s, where
// w = tan ξ = w0 − ln(1 − s (1 − e^{−C1 Δw})) / C1 makes e^{−C1 (w − w0)} uniform:
//   La = 2 I0 κt e^{−κt dsv} / h · ∫_{w0}^{w1} e^{−C1 (w − w0)} p(2 atan w) / (1 + w²) dw.
// Fixed cost and float-friendly: the double twin of what the tabulated path and the shader use where
// the table difference cancels. Accurate where the integrand has no peak inside the ray (light behind
// the viewer or beyond the ray's end), which is where it is used. Exact HG with |g| >=
// BRUME_AIRLIGHT_FALLBACK_PEAK_G and a ray reaching within BRUME_AIRLIGHT_FALLBACK_PEAK_REACH of the
// phase peak (θ = π at the far end for g < 0, θ = 0 for g > 0): the weak-decay rule places its nodes
// by δ = w tan z about the peak (w = (1 − |g|)/√|g|), which flattens HG's peak.
[[nodiscard]] double airlight_fallback(const AirlightRay& ray, const AirlightPhase& phase);

}  // namespace brume::airlight

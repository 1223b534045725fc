// Airlight La from the H tables in float, step for step as airlight_math.glsl computes it on the GPU.
//
// La = C0 / (1 + C1) · Σ_c w_c [G_c(a, b_d) − G_c(a, b_0)], C0 = κt I0 e^{−κt t} / h, C1 = κt h
// (Eq. 5 / 14 with G = (1+u) H). Where the difference cancels — (G_0(b_d) − G_0(b_0)) / G_0(b_d)
// below BRUME_AIRLIGHT_CANCEL_RATIO, or e^{−κt t} beyond float range — it switches to the float
// form of airlight_fallback() (reference README item 4: light behind the viewer in dense fog),
// the same operations as the shader's.
#pragma once

#include <array>

#include "brume/airlight/airlight_ray.hpp"
#include "brume/airlight/h_table.hpp"

namespace brume::airlight {

// The per-frame CPU side of the phase: w_k = (2k+1) g^k for k <= N (0 above), or {1} for exact mode.
struct PhaseWeights {
  std::array<float, kLegendreChannels> w{};
  bool exact = false;
};
[[nodiscard]] PhaseWeights phase_weights(const AirlightPhase& phase);

// The channel-independent float geometry of one ray and one light: computed once per light and
// shared by a pixel's RGB channels (only κt and I0 differ between them).
struct RayGeometryF {
  float h = 0, t = 0;
  float num0 = 0, den0 = 0;  // tan ξ0 = num0 / den0
  bool infinite = true;      // D = ∞ (or >= BRUME_AIRLIGHT_INF_LENGTH)
  float numd = 0, dend = 0;  // tan ξd = numd / dend (finite rays)
  double length = 0.0;       // D as given (the fallback's branch)
};
[[nodiscard]] RayGeometryF ray_geometry(const AirlightRay& ray);

// Table coordinates of one ray (shared by the CPU path, the shader and the tests).
struct HLookup {
  float a = 0, b0 = 0, bd = 0;  // u axis; row coordinate h_axis_s(b) at the eye (θ0) and at the ray's end (θd)
  float h = 0, t = 0, u = 0;
};
[[nodiscard]] HLookup h_lookup(const RayGeometryF& g, float kt);
[[nodiscard]] HLookup h_lookup(const AirlightRay& ray);

// `table` is the Legendre table in legendre mode and the exact table (built for phase.g) in exact mode.
// `used_fallback`, when given, reports which evaluation ran.
[[nodiscard]] float airlight_tabulated(const AirlightRay& ray, const AirlightPhase& phase, const HTable& table,
                                       bool* used_fallback = nullptr);
// The same for one channel of a precomputed geometry (`pw` = phase_weights(phase)): the same arithmetic.
[[nodiscard]] float airlight_tabulated(const RayGeometryF& g, float kt, float intensity, const AirlightPhase& phase,
                                       const PhaseWeights& pw, const HTable& table, bool* used_fallback = nullptr);

}  // namespace brume::airlight

// Henyey–Greenstein phase function (normalised over the sphere) and its truncated Legendre series.
//
// Convention: cos_theta is the cosine of the scattering angle between the direction light travels
// before scattering and after it; cos_theta = 1 is forward scattering. Both integrate to 1 over
// the sphere (the series for any order N, since only its k = 0 term has a non-zero integral).
#pragma once

namespace brume::math {

// p(θ) = (1 − g²) / (4π (1 + g² − 2 g cos θ)^{3/2}), 1/sr. Requires |g| < 1.
[[nodiscard]] double hg_phase(double g, double cos_theta);

// (1/4π) Σ_{k=0}^{order} (2k+1) g^k P_k(cos θ), 1/sr. Not clamped: it goes negative for large g
// and small orders (see docs/airlight/legendre_error.md).
[[nodiscard]] double hg_legendre_phase(double g, int order, double cos_theta);

}  // namespace brume::math

// The exact solution of the albedo problem for isotropic scattering in a semi-infinite medium with
// an index-matched boundary (Chandrasekhar's H-function), the check of the random walk where no
// diffusion approximation enters: light arriving at cos(theta) = mu0 is reflected in total
// (hemispherical albedo) with  A(mu0) = 1 - H(mu0) sqrt(1 - albedo).
#pragma once

namespace brume::subsurface_mc {

// H(mu) for single-scattering albedo in (0, 1], mu in [0, 1]: the fixed point of
//   H(mu) = 1 / (1 - (albedo / 2) mu integral_0^1 H(mu') / (mu + mu') dmu')
// on a 64-node Gauss-Legendre rule in sqrt(mu), iterated until no node moves by 1e-13 in a sweep.
[[nodiscard]] double chandrasekhar_h(double albedo, double mu);

// A(mu0) = 1 - H(mu0) sqrt(1 - albedo).
[[nodiscard]] double isotropic_plane_albedo(double albedo, double mu0);

}  // namespace brume::subsurface_mc

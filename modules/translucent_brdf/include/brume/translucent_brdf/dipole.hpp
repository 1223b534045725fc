// Jensen et al. 2001's dipole diffusion profile for a semi-infinite homogeneous medium: the diffuse
// reflectance Rd(r) a unit point of incident flux produces at distance r, its integral over the
// plane, and radii drawn in proportion to r Rd(r) (what an image-space gather integrates against).
//
// Lengths: any consistent unit (mm with 1/mm coefficients, m with 1/m); Rd(r) is in 1/length^2.
// The double functions require a material that passed validate() and r >= 0; the Result forms
// check their input and name the bad parameter.
#pragma once

#include "brume/base/error.hpp"

namespace brume::translucent_brdf {

struct DipoleMaterial {
  double sigma_s_prime;  // reduced scattering sigma_s (1 - g), >= 0
  double sigma_a;        // absorption, >= 0; sigma_s' + sigma_a > 0
  double eta;            // relative refractive index of the medium, >= 1
};

// Finite, sigma_s' >= 0, sigma_a >= 0, sigma_s' + sigma_a > 0, eta in [1, 10].
[[nodiscard]] Status validate(const DipoleMaterial& m);

// Jensen's polynomial fit of the internal diffuse Fresnel reflectance:
// Fdr = -1.440/eta^2 + 0.710/eta + 0.668 + 0.0636 eta (within ~7e-4 of the integral, eta 1.3-1.5).
[[nodiscard]] double diffuse_fresnel_reflectance(double eta);

// The derived quantities of the dipole, computed once per material.
struct DipoleCoefficients {
  double sigma_t_prime;  // sigma_s' + sigma_a
  double alpha_prime;    // sigma_s' / sigma_t'
  double sigma_tr;       // sqrt(3 sigma_a sigma_t'), the effective transport coefficient
  double fdr;            // diffuse_fresnel_reflectance(eta)
  double a;              // (1 + Fdr) / (1 - Fdr), the boundary mismatch
  double zr;             // depth of the real source, 1 / sigma_t'
  double zv;             // height of the virtual source, zr (1 + 4A/3)
};
[[nodiscard]] DipoleCoefficients dipole_coefficients(const DipoleMaterial& m);

// Rd(r) = alpha'/(4 pi) [zr (sigma_tr dr + 1) e^{-sigma_tr dr} / dr^3 + zv (sigma_tr dv + 1) e^{-sigma_tr dv} / dv^3],
// dr = sqrt(r^2 + zr^2), dv = sqrt(r^2 + zv^2).
[[nodiscard]] double dipole_rd(const DipoleMaterial& m, double r);
[[nodiscard]] double dipole_rd(const DipoleCoefficients& c, double r);
[[nodiscard]] Result<double> dipole_rd_checked(const DipoleMaterial& m, double r);

// 2 pi integral_0^inf Rd(r) r dr in closed form: (alpha'/2) (e^{-sigma_tr zr} + e^{-sigma_tr zv})
// = (alpha'/2) (1 + e^{-(4/3) A sqrt(3(1 - alpha'))}) e^{-sqrt(3(1 - alpha'))}.
[[nodiscard]] double dipole_rd_total(const DipoleMaterial& m);
[[nodiscard]] double dipole_rd_total(const DipoleCoefficients& c);

// 2 pi integral_0^R Rd(r) r dr in closed form (each source's term integrates exactly because
// d/dd[-e^{-s d}/d] = (s d + 1) e^{-s d}/d^2 and r dr = d dd); tends to dipole_rd_total as R grows.
[[nodiscard]] double dipole_rd_within(const DipoleCoefficients& c, double radius);

// The radius whose share of the total, dipole_rd_within(R) / dipole_rd_total, is u: the exact
// inverse of the closed-form CDF (safeguarded Newton on the CDF, to ~1e-12 relative), so radii
// drawn with u uniform in [0, 1) have the density 2 pi r Rd(r) / Rd_total. Requires u in [0, 1).
// sigma_a = 0 gives a heavy (1/r) tail: u close to 1 returns very large radii, never infinity.
[[nodiscard]] double dipole_sample_radius(const DipoleMaterial& m, double u);
[[nodiscard]] double dipole_sample_radius(const DipoleCoefficients& c, double u);
[[nodiscard]] Result<double> dipole_sample_radius_checked(const DipoleMaterial& m, double u);

// The density of dipole_sample_radius over r: 2 pi r Rd(r) / Rd_total (1/length).
[[nodiscard]] double dipole_radius_pdf(const DipoleCoefficients& c, double r);

}  // namespace brume::translucent_brdf

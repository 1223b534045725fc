// CPU reference (double, one colour channel) of each term of Wang et al.'s Eq. 4 at one surface
// point:  Lo = lambda1 (Ls + Ld + La) + lambda2 (lambda_s Lss + lambda_m Lsm) + lambda3 Lcr.
//
// Directions are unit vectors pointing away from the surface (to the eye, to the light); the
// normal points out of the medium. Irradiances are per unit area perpendicular to the light
// (the light's E at normal incidence); radiances come out in the same unit per steradian.
// Functions without `checked` require valid input (see each *_checked / validate).
#pragma once

#include <glm/vec3.hpp>
#include <span>

#include "brume/base/error.hpp"
#include "brume/translucent_brdf/dipole.hpp"

namespace brume::translucent_brdf {

// The weights of Eq. 4. Wang et al. give no numbers for them; 1 everywhere makes Eq. 4 the plain
// sum of its terms, which is what the paper's pictures are described as ("the linear accumulation").
struct BrdfSssWeights {
  double lambda1 = 1.0;   // Phong (Ls + Ld + La)
  double lambda2 = 1.0;   // subsurface (lambda_s Lss + lambda_m Lsm)
  double lambda3 = 1.0;   // compensational transmission Lcr
  double lambda_s = 1.0;  // single scattering within the subsurface term
  double lambda_m = 1.0;  // multiple scattering within the subsurface term
};
// Every weight finite and >= 0; the error names the weight.
[[nodiscard]] Status validate(const BrdfSssWeights& w);

// Blinn-Phong with the half vector H of Eq. 9: Ld = kd max(0, N.L) E, Ls = ks max(0, N.H)^shininess
// max(0, N.L) E (0 when the light is below the surface), La = ka E_ambient.
struct PhongParams {
  double kd = 0.5;
  double ks = 0.04;
  double ka = 0.05;
  double shininess = 32.0;
};
struct PhongTerms {
  double ls = 0.0, ld = 0.0, la = 0.0;
  [[nodiscard]] double sum() const { return ls + ld + la; }
};
[[nodiscard]] Status validate(const PhongParams& p);
[[nodiscard]] PhongTerms phong_terms(const PhongParams& p, glm::dvec3 n, glm::dvec3 to_eye, glm::dvec3 to_light,
                                     double light_irradiance, double ambient_irradiance);

// Unpolarised Fresnel reflectance of light arriving from outside (index 1) at a medium of relative
// index eta >= 1 with cos(incidence) = cos_i in [0, 1]; transmittance is 1 - R.
[[nodiscard]] double fresnel_reflectance(double eta, double cos_i);
[[nodiscard]] inline double fresnel_transmittance(double eta, double cos_i) { return 1.0 - fresnel_reflectance(eta, cos_i); }

// The direction inside the medium of light crossing the surface along -w (w away from the surface,
// n out of the medium): Snell's law; points into the medium (dot(result, n) < 0).
[[nodiscard]] glm::dvec3 refract_inward(glm::dvec3 w, glm::dvec3 n, double eta);

// The medium as the single-scattering term sees it: sigma_s = sigma_s' / (1 - g), sigma_t = sigma_s + sigma_a.
struct SingleScatterMedium {
  double sigma_s;
  double sigma_t;
};
[[nodiscard]] SingleScatterMedium single_scatter_medium(const DipoleMaterial& m, double g);

// s of Eq. 7: the length along the refracted outgoing path (from xo into the medium, against the
// refracted eye direction) to where it meets the refracted incident path entering at xi; when the
// two lines are skew, the point of closest approach on the outgoing path; clamped to >= 0.
[[nodiscard]] double single_scatter_path_length(glm::dvec3 xo, glm::dvec3 to_eye, glm::dvec3 xi, glm::dvec3 to_light,
                                                glm::dvec3 n, double eta);

// Eq. 7: Lss = 2 sigma_s alpha e^{-sigma_tc s} L_BRDF, alpha = sigma_s / sigma_t the albedo,
// sigma_tc = sigma_t (1 + |N.wo'| / |N.wi'|) (Jensen's combined extinction for a homogeneous
// medium, wi', wo' the refracted directions). sigma_s carries 1/length: like the paper, the
// result is a radiance only in the length unit the coefficients are given in.
[[nodiscard]] double lss_from_brdf(const SingleScatterMedium& med, double sigma_tc, double s, double l_brdf);
[[nodiscard]] double combined_extinction(const SingleScatterMedium& med, double cos_wo_inside, double cos_wi_inside);

// One neighbourhood sample of Eq. 9: its path length s, the combined extinction, the BRDF
// radiance it carries and N.H there. Eq. 9: Lss = sum_j weight_j 2 sigma_s alpha e^{-sigma_tc_j s_j} L_j (N.H_j)^tau.
struct SingleScatterSample {
  double s;
  double sigma_tc;
  double l_brdf;
  double n_dot_h;
  double weight;
};
[[nodiscard]] double lss_gather(const SingleScatterMedium& med, std::span<const SingleScatterSample> samples, double tau);
[[nodiscard]] Result<double> lss_gather_checked(const SingleScatterMedium& med,
                                                std::span<const SingleScatterSample> samples, double tau);

// Lsm by Monte Carlo over neighbours (Jensen's Eq. for Sd with the dipole):
//   Lsm = Ft(eta, cos_o) / pi * (1/N) sum_j Rd(r_j) E_j / pdf_j,
// r_j the distance from xo, E_j the irradiance transmitted into the medium at the neighbour (its
// Fresnel factor already applied), pdf_j the density of that neighbour over the surface (1/length^2).
struct IrradianceSample {
  double distance;
  double irradiance;
  double pdf;
};
[[nodiscard]] double lsm_estimate(const DipoleCoefficients& c, double eta, double cos_o,
                                  std::span<const IrradianceSample> samples);
[[nodiscard]] Result<double> lsm_estimate_checked(const DipoleMaterial& m, double cos_o,
                                                  std::span<const IrradianceSample> samples);
// The surface density of a point drawn at radius r by dipole_sample_radius and a uniform angle:
// pdf_r(r) / (2 pi r) = Rd(r) / Rd_total.
[[nodiscard]] double dipole_area_pdf(const DipoleCoefficients& c, double r);

// Lcr, the "compensational transmission" (Fresnel in, Fresnel out): light from a source behind the
// object that crosses it along the refracted view ray, which neither the Phong lobe nor the
// semi-infinite dipole carries (the back-lighting of thin parts):
//   Lcr = Ft(eta, cos_back) Ft(eta, cos_o) e^{-sigma_t' d} E_back / pi,
// d the thickness along the refracted view ray, cos_back the cosine at the back face between its
// normal and the light, cos_o = N.V at xo. sigma_t' = sigma_s' + sigma_a: forward-peaked scattering
// removes little light from the path, so the reduced extinction stands for the total.
[[nodiscard]] double lcr_term(const DipoleMaterial& m, double cos_o, double cos_back, double thickness,
                              double back_irradiance);
[[nodiscard]] Result<double> lcr_term_checked(const DipoleMaterial& m, double cos_o, double cos_back,
                                              double thickness, double back_irradiance);

// Eq. 4 from its terms.
struct BrdfSssTerms {
  PhongTerms phong;
  double lss = 0.0;
  double lsm = 0.0;
  double lcr = 0.0;
};
[[nodiscard]] double combine_terms(const BrdfSssWeights& w, const BrdfSssTerms& t);

}  // namespace brume::translucent_brdf

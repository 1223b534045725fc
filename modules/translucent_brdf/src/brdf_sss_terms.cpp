// The terms of Wang et al.'s Eq. 4 at one point, in double precision.
#include "brume/translucent_brdf/brdf_sss_terms.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "brume/translucent_brdf/translucent_brdf_error.hpp"

namespace brume::translucent_brdf {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

Status check_weight(double v, const char* name) {
  if (!finite_nonneg(v))
    return make_error(TranslucentBrdfErrc::bad_term_input, "BrdfSssWeights: {} = {} is not finite and >= 0", name, v);
  return {};
}

Status check_medium(const SingleScatterMedium& med, std::string_view where) {
  if (!finite_nonneg(med.sigma_s) || !std::isfinite(med.sigma_t) || !(med.sigma_t > 0.0) || med.sigma_s > med.sigma_t)
    return make_error(TranslucentBrdfErrc::bad_material,
                      "{}: sigma_s = {}, sigma_t = {}: need 0 <= sigma_s <= sigma_t, sigma_t > 0 and finite", where,
                      med.sigma_s, med.sigma_t);
  return {};
}

Status check_cos(double c, const char* name, std::string_view where) {
  if (!(c >= 0.0 && c <= 1.0))
    return make_error(TranslucentBrdfErrc::bad_term_input, "{}: {} = {} is not in [0, 1]", where, name, c);
  return {};
}

}  // namespace

Status validate(const BrdfSssWeights& w) {
  BRUME_TRY(check_weight(w.lambda1, "lambda1"));
  BRUME_TRY(check_weight(w.lambda2, "lambda2"));
  BRUME_TRY(check_weight(w.lambda3, "lambda3"));
  BRUME_TRY(check_weight(w.lambda_s, "lambda_s"));
  BRUME_TRY(check_weight(w.lambda_m, "lambda_m"));
  return {};
}

Status validate(const PhongParams& p) {
  const std::pair<double, const char*> fields[] = {
      {p.kd, "kd"}, {p.ks, "ks"}, {p.ka, "ka"}, {p.shininess, "shininess"}};
  for (const auto& [v, name] : fields)
    if (!finite_nonneg(v))
      return make_error(TranslucentBrdfErrc::bad_term_input, "PhongParams: {} = {} is not finite and >= 0", name, v);
  return {};
}

PhongTerms phong_terms(const PhongParams& p, glm::dvec3 n, glm::dvec3 to_eye, glm::dvec3 to_light,
                       double light_irradiance, double ambient_irradiance) {
  PhongTerms t;
  t.la = p.ka * ambient_irradiance;
  const double n_dot_l = glm::dot(n, to_light);
  if (n_dot_l <= 0.0) return t;
  t.ld = p.kd * n_dot_l * light_irradiance;
  const glm::dvec3 h_sum = to_eye + to_light;
  const double h_len = glm::length(h_sum);
  if (h_len > 0.0) {
    const double n_dot_h = std::max(0.0, glm::dot(n, h_sum / h_len));
    t.ls = p.ks * std::pow(n_dot_h, p.shininess) * n_dot_l * light_irradiance;
  }
  return t;
}

double fresnel_reflectance(double eta, double cos_i) {
  // Grazing light is reflected whole; at eta = 1 the ratios below would be 0/0 there.
  if (cos_i <= 0.0) return 1.0;
  const double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
  const double cos_t = std::sqrt(std::max(0.0, 1.0 - sin2_t));
  const double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  const double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

glm::dvec3 refract_inward(glm::dvec3 w, glm::dvec3 n, double eta) {
  const double cos_i = glm::dot(w, n);
  const double sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
  const double cos_t = std::sqrt(std::max(0.0, 1.0 - sin2_t));
  return -w / eta + (cos_i / eta - cos_t) * n;
}

SingleScatterMedium single_scatter_medium(const DipoleMaterial& m, double g) {
  const double sigma_s = m.sigma_s_prime / (1.0 - g);
  return {sigma_s, sigma_s + m.sigma_a};
}

double single_scatter_path_length(glm::dvec3 xo, glm::dvec3 to_eye, glm::dvec3 xi, glm::dvec3 to_light, glm::dvec3 n,
                                  double eta) {
  const glm::dvec3 p = refract_inward(to_eye, n, eta);    // from xo into the medium
  const glm::dvec3 q = refract_inward(to_light, n, eta);  // from xi into the medium
  const glm::dvec3 w0 = xo - xi;
  const double b = glm::dot(p, q), d = glm::dot(p, w0), e = glm::dot(q, w0);
  const double denom = 1.0 - b * b;
  // Parallel paths never meet: the point of the outgoing path nearest to xi stands for it.
  const double t = denom > 1e-12 ? (b * e - d) / denom : -d;
  return std::max(0.0, t);
}

double combined_extinction(const SingleScatterMedium& med, double cos_wo_inside, double cos_wi_inside) {
  return med.sigma_t * (1.0 + std::fabs(cos_wo_inside) / std::fabs(cos_wi_inside));
}

double lss_from_brdf(const SingleScatterMedium& med, double sigma_tc, double s, double l_brdf) {
  const double albedo = med.sigma_s / med.sigma_t;
  // s = 0 with an infinite sigma_tc (grazing refracted light) is the point itself: no attenuation.
  const double attenuation = s > 0.0 ? std::exp(-sigma_tc * s) : 1.0;
  return 2.0 * med.sigma_s * albedo * attenuation * l_brdf;
}

double lss_gather(const SingleScatterMedium& med, std::span<const SingleScatterSample> samples, double tau) {
  double sum = 0.0;
  for (const SingleScatterSample& s : samples)
    sum += s.weight * lss_from_brdf(med, s.sigma_tc, s.s, s.l_brdf) * std::pow(std::max(0.0, s.n_dot_h), tau);
  return sum;
}

Result<double> lss_gather_checked(const SingleScatterMedium& med, std::span<const SingleScatterSample> samples,
                                  double tau) {
  BRUME_TRY(check_medium(med, "lss_gather"));
  if (!finite_nonneg(tau))
    return make_error(TranslucentBrdfErrc::bad_term_input, "lss_gather: tau = {} is not finite and >= 0", tau);
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const SingleScatterSample& s = samples[j];
    if (!finite_nonneg(s.s) || !(s.sigma_tc >= 0.0) || std::isnan(s.sigma_tc) || !finite_nonneg(s.l_brdf) ||
        !(s.n_dot_h >= -1.0 && s.n_dot_h <= 1.0) || !finite_nonneg(s.weight))
      return make_error(TranslucentBrdfErrc::bad_sample,
                        "lss_gather: samples[{}] (s = {}, sigma_tc = {}, l_brdf = {}, n_dot_h = {}, weight = {}) is not "
                        "valid: s, l_brdf, weight finite and >= 0, sigma_tc >= 0, n_dot_h in [-1, 1]",
                        j, s.s, s.sigma_tc, s.l_brdf, s.n_dot_h, s.weight);
  }
  return lss_gather(med, samples, tau);
}

double dipole_area_pdf(const DipoleCoefficients& c, double r) { return dipole_rd(c, r) / dipole_rd_total(c); }

double lsm_estimate(const DipoleCoefficients& c, double eta, double cos_o, std::span<const IrradianceSample> samples) {
  if (samples.empty()) return 0.0;
  double sum = 0.0;
  for (const IrradianceSample& s : samples) sum += dipole_rd(c, s.distance) * s.irradiance / s.pdf;
  return fresnel_transmittance(eta, cos_o) / kPi * sum / static_cast<double>(samples.size());
}

Result<double> lsm_estimate_checked(const DipoleMaterial& m, double cos_o, std::span<const IrradianceSample> samples) {
  BRUME_TRY(validate(m));
  BRUME_TRY(check_cos(cos_o, "cos_o", "lsm_estimate"));
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const IrradianceSample& s = samples[j];
    if (!finite_nonneg(s.distance) || !finite_nonneg(s.irradiance) || !std::isfinite(s.pdf) || !(s.pdf > 0.0))
      return make_error(TranslucentBrdfErrc::bad_sample,
                        "lsm_estimate: samples[{}] (distance = {}, irradiance = {}, pdf = {}) is not valid: distance and "
                        "irradiance finite and >= 0, pdf finite and > 0",
                        j, s.distance, s.irradiance, s.pdf);
  }
  return lsm_estimate(dipole_coefficients(m), m.eta, cos_o, samples);
}

double lcr_term(const DipoleMaterial& m, double cos_o, double cos_back, double thickness, double back_irradiance) {
  const double sigma_t_prime = m.sigma_s_prime + m.sigma_a;
  return fresnel_transmittance(m.eta, cos_back) * fresnel_transmittance(m.eta, cos_o) *
         std::exp(-sigma_t_prime * thickness) * back_irradiance / kPi;
}

Result<double> lcr_term_checked(const DipoleMaterial& m, double cos_o, double cos_back, double thickness,
                                double back_irradiance) {
  BRUME_TRY(validate(m));
  BRUME_TRY(check_cos(cos_o, "cos_o", "lcr_term"));
  BRUME_TRY(check_cos(cos_back, "cos_back", "lcr_term"));
  if (!finite_nonneg(thickness))
    return make_error(TranslucentBrdfErrc::bad_radius, "lcr_term: thickness = {} is not finite and >= 0", thickness);
  if (!finite_nonneg(back_irradiance))
    return make_error(TranslucentBrdfErrc::bad_term_input, "lcr_term: back_irradiance = {} is not finite and >= 0",
                      back_irradiance);
  return lcr_term(m, cos_o, cos_back, thickness, back_irradiance);
}

double combine_terms(const BrdfSssWeights& w, const BrdfSssTerms& t) {
  return w.lambda1 * t.phong.sum() + w.lambda2 * (w.lambda_s * t.lss + w.lambda_m * t.lsm) + w.lambda3 * t.lcr;
}

}  // namespace brume::translucent_brdf

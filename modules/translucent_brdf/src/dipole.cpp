// Jensen's dipole: coefficients, Rd(r), its closed-form integrals and their inverse.
#include "brume/translucent_brdf/dipole.hpp"

#include <cmath>

#include "brume/base/assert.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"

namespace brume::translucent_brdf {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The Fdr fit reaches 1 (A infinite) near eta = 3.85; past eta = 3 it is far outside the range it
// was fitted on, so larger indices are rejected rather than extrapolated.
constexpr double kMaxEta = 3.0;

// One source's share of 2 pi integral_R^inf Rd r dr, without the alpha'/2 factor: z e^{-s d}/d.
// Past r ~ 1e154, r^2 overflows: both functions have fallen to 0 long before, and without the
// early return inf * 0 would make them NaN.
double source_tail(double sigma_tr, double z, double radius) {
  const double d = std::sqrt(radius * radius + z * z);
  if (!std::isfinite(d)) return 0.0;
  return z * std::exp(-sigma_tr * d) / d;
}

double source_term(double sigma_tr, double z, double r2) {
  const double d = std::sqrt(r2 + z * z);
  if (!std::isfinite(d)) return 0.0;
  return z * (sigma_tr * d + 1.0) * std::exp(-sigma_tr * d) / (d * d * d);
}

}  // namespace

Status validate(const DipoleMaterial& m) {
  if (!std::isfinite(m.sigma_s_prime) || m.sigma_s_prime < 0.0)
    return make_error(TranslucentBrdfErrc::bad_material, "DipoleMaterial: sigma_s_prime = {} is not finite and >= 0",
                      m.sigma_s_prime);
  if (!std::isfinite(m.sigma_a) || m.sigma_a < 0.0)
    return make_error(TranslucentBrdfErrc::bad_material, "DipoleMaterial: sigma_a = {} is not finite and >= 0",
                      m.sigma_a);
  if (!(m.sigma_s_prime + m.sigma_a > 0.0))
    return make_error(TranslucentBrdfErrc::bad_material,
                      "DipoleMaterial: sigma_s_prime + sigma_a = 0: no medium (the real source would lie at infinite depth)");
  if (!(m.eta >= 1.0 && m.eta <= kMaxEta))
    return make_error(TranslucentBrdfErrc::bad_material, "DipoleMaterial: eta = {} is not in [1, {}]", m.eta, kMaxEta);
  return {};
}

double diffuse_fresnel_reflectance(double eta) { return -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta; }

DipoleCoefficients dipole_coefficients(const DipoleMaterial& m) {
  BRUME_ASSERT(validate(m).ok(), "dipole_coefficients: the material did not pass validate()");
  DipoleCoefficients c{};
  c.sigma_t_prime = m.sigma_s_prime + m.sigma_a;
  c.alpha_prime = m.sigma_s_prime / c.sigma_t_prime;
  c.sigma_tr = std::sqrt(3.0 * m.sigma_a * c.sigma_t_prime);
  c.fdr = diffuse_fresnel_reflectance(m.eta);
  c.a = (1.0 + c.fdr) / (1.0 - c.fdr);
  c.zr = 1.0 / c.sigma_t_prime;
  c.zv = c.zr * (1.0 + 4.0 * c.a / 3.0);
  return c;
}

double dipole_rd(const DipoleCoefficients& c, double r) {
  const double r2 = r * r;
  return c.alpha_prime / (4.0 * kPi) * (source_term(c.sigma_tr, c.zr, r2) + source_term(c.sigma_tr, c.zv, r2));
}

double dipole_rd(const DipoleMaterial& m, double r) { return dipole_rd(dipole_coefficients(m), r); }

Result<double> dipole_rd_checked(const DipoleMaterial& m, double r) {
  BRUME_TRY(validate(m));
  if (!(r >= 0.0) || std::isnan(r))
    return make_error(TranslucentBrdfErrc::bad_radius, "dipole_rd: r = {} is not >= 0", r);
  return dipole_rd(m, r);
}

double dipole_rd_total(const DipoleCoefficients& c) {
  return 0.5 * c.alpha_prime * (std::exp(-c.sigma_tr * c.zr) + std::exp(-c.sigma_tr * c.zv));
}

double dipole_rd_total(const DipoleMaterial& m) { return dipole_rd_total(dipole_coefficients(m)); }

double dipole_rd_within(const DipoleCoefficients& c, double radius) {
  if (!(radius > 0.0)) return 0.0;
  if (std::isinf(radius)) return dipole_rd_total(c);
  const double head_r = std::exp(-c.sigma_tr * c.zr) - source_tail(c.sigma_tr, c.zr, radius);
  const double head_v = std::exp(-c.sigma_tr * c.zv) - source_tail(c.sigma_tr, c.zv, radius);
  return 0.5 * c.alpha_prime * (head_r + head_v);
}

double dipole_radius_pdf(const DipoleCoefficients& c, double r) {
  return 2.0 * kPi * r * dipole_rd(c, r) / dipole_rd_total(c);
}

double dipole_sample_radius(const DipoleCoefficients& c, double u) {
  BRUME_ASSERT(u >= 0.0 && u < 1.0, "dipole_sample_radius: u must lie in [0, 1)");
  if (u <= 0.0 || c.alpha_prime <= 0.0) return 0.0;
  // Solve for R in the form that keeps its digits: the head (mass inside R) for u < 1/2, the tail
  // (mass beyond R, no cancellation for large R) above.
  const double t_r = std::exp(-c.sigma_tr * c.zr), t_v = std::exp(-c.sigma_tr * c.zv);
  const bool use_tail = u >= 0.5;
  const double target = use_tail ? (1.0 - u) * (t_r + t_v) : u * (t_r + t_v);
  // Both forms of g increase with R, at the rate R (term_r + term_v): 2 pi R Rd(R) without alpha'/2.
  auto g = [&](double radius) {
    const double tail = source_tail(c.sigma_tr, c.zr, radius) + source_tail(c.sigma_tr, c.zv, radius);
    return use_tail ? target - tail : (t_r + t_v - tail) - target;
  };
  auto dg = [&](double radius) {
    const double r2 = radius * radius;
    return radius * (source_term(c.sigma_tr, c.zr, r2) + source_term(c.sigma_tr, c.zv, r2));
  };
  double lo = 0.0, hi = c.zr;
  while (g(hi) < 0.0) {
    lo = hi;
    hi *= 2.0;
  }
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double gx = g(x);
    if (gx == 0.0) return x;
    if (gx < 0.0)
      lo = x;
    else
      hi = x;
    const double d = dg(x);
    double next = d > 0.0 ? x - gx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - x) <= 1e-15 * x || hi - lo <= 1e-15 * hi) return next;
    x = next;
  }
  return x;
}

double dipole_sample_radius(const DipoleMaterial& m, double u) { return dipole_sample_radius(dipole_coefficients(m), u); }

Result<double> dipole_sample_radius_checked(const DipoleMaterial& m, double u) {
  BRUME_TRY(validate(m));
  if (!(u >= 0.0 && u < 1.0))
    return make_error(TranslucentBrdfErrc::bad_sample, "dipole_sample_radius: u = {} is not in [0, 1)", u);
  return dipole_sample_radius(m, u);
}

}  // namespace brume::translucent_brdf

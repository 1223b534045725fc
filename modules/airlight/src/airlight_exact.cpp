// Airlight by quadrature of the well-conditioned angle form, adaptive (reference) and fixed-rule (fallback).
#include "brume/airlight/airlight_exact.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "airlight_constants.h"
#include "brume/math/adaptive_quadrature.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/gauss_legendre.hpp"
#include "brume/math/hg_phase.hpp"

namespace brume::airlight {

using math::kHalfPi;
using math::kPi;

double phase_value(const AirlightPhase& phase, double cos_theta) {
  if (phase.mode == PhaseMode::kExact) return math::hg_phase(phase.g, cos_theta);
  return math::hg_legendre_phase(phase.g, phase.order, cos_theta);
}

double regularised_h(const AirlightRay& ray) {
  return std::max(ray.dsv * std::sin(std::clamp(ray.gamma, 0.0, kPi)), BRUME_AIRLIGHT_MIN_DISTANCE);
}

namespace {

// Above this decay C1·Δw across the ray the fallback maps the exponential away (else uniform in ξ).
constexpr double kFallbackExpMapThreshold = BRUME_AIRLIGHT_FALLBACK_EXPMAP;
constexpr double kFallbackExpMapScale = BRUME_AIRLIGHT_FALLBACK_EXPSCALE;

// Geometry shared by both evaluations; h regularised, the light moved off the ray by at most h_min.
struct AngleForm {
  double h, t, dsv, theta0, theta_d;
};

AngleForm angle_form(const AirlightRay& ray) {
  AngleForm f{};
  const double gamma = std::clamp(ray.gamma, 0.0, kPi);
  f.h = regularised_h(ray);
  f.t = ray.dsv * std::cos(gamma);
  f.dsv = std::sqrt(f.h * f.h + f.t * f.t);  // = dsv unless h was clamped
  f.theta0 = std::atan2(-f.t, f.h);          // = γ − π/2
  f.theta_d = std::isinf(ray.length) ? kHalfPi : std::atan2(ray.length - f.t, f.h);
  return f;
}

}  // namespace

double airlight_exact(const AirlightRay& ray, const AirlightPhase& phase) {
  if (ray.kt <= 0.0 || ray.length <= 0.0 || ray.intensity <= 0.0) return 0.0;
  const AngleForm f = angle_form(ray);
  const double c1 = ray.kt * f.h;
  const double w0 = (f.dsv - f.t) / f.h;  // tan(γ/2), exact also when γ → π
  auto integrand = [&](double tau) {
    const double xi = 0.25 * kPi + 0.5 * tau;
    const double w = std::tan(xi);
    const double e = std::exp(-ray.kt * f.dsv - c1 * (w - w0));
    return e * phase_value(phase, -std::sin(tau));
  };
  std::array<double, 3> br{};
  std::size_t nb = 0;
  br[nb++] = f.theta0;
  if (f.theta0 < 0.0 && f.theta_d > 0.0) br[nb++] = 0.0;  // closest approach: the glow's peak
  br[nb++] = f.theta_d;
  if (!(f.theta_d > f.theta0)) return 0.0;
  math::QuadratureOptions opt;
  opt.abs_tol = 0.0;
  opt.rel_tol = 1e-11;
  opt.max_intervals = 2000;
  auto fv = [&](double x, std::span<double, 1> out) { out[0] = integrand(x); };
  const auto r = math::integrate_adaptive_n<1>(fv, std::span<const double>(br.data(), nb), opt);
  return ray.kt * ray.intensity / f.h * r.value[0];
}

double airlight_fallback(const AirlightRay& ray, const AirlightPhase& phase) {
  if (ray.kt <= 0.0 || ray.length <= 0.0 || ray.intensity <= 0.0) return 0.0;
  static const math::GaussLegendreRule rule = math::gauss_legendre_rule(BRUME_AIRLIGHT_FALLBACK_NODES);
  const AngleForm f = angle_form(ray);
  const double c1 = ray.kt * f.h;
  const double w0 = (f.dsv - f.t) / f.h;
  // C1·Δw = κt (d_end + D − dsv) with d_end the light's distance from the ray's end.
  double c1_dw = 0.0;
  if (std::isinf(ray.length)) {
    c1_dw = std::numeric_limits<double>::infinity();
  } else {
    const double d_end = std::sqrt(f.h * f.h + (ray.length - f.t) * (ray.length - f.t));
    c1_dw = ray.kt * (d_end + ray.length - f.dsv);
  }
  const double pre = 2.0 * ray.intensity * ray.kt * std::exp(-ray.kt * f.dsv) / f.h;
  // The exponential map pays only where the decay length 1/C1 is shorter than q's scale (1 + w0).
  if (c1_dw < kFallbackExpMapThreshold || c1 * (1.0 + w0) < kFallbackExpMapScale) {
    // The exponent changes little over the ray: uniform rule in ξ, where p(2ξ) is smooth and bounded.
    // ξ1 − ξ0 = (θd − θ0)/2 from one atan2 (x1 − x0 = D/h exactly): no cancellation for short rays.
    const double xi0 = std::atan(w0);
    const double dtheta = std::isinf(ray.length) ? std::atan2(f.h, -f.t)
                                                 : std::atan2(f.h * ray.length, f.h * f.h - f.t * (ray.length - f.t));
    const double dxi = 0.5 * dtheta;
    double sum = 0.0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double off = 0.5 * dxi * (rule.nodes[i] + 1.0);
      const double xi = xi0 + off;
      const double dtan = std::sin(off) / std::max(std::cos(xi) * std::cos(xi0), 1e-300);
      sum += 0.5 * rule.weights[i] * std::exp(-c1 * dtan) * phase_value(phase, std::cos(2.0 * xi));
    }
    return std::max(0.0, pre * dxi * sum);
  }
  // Strong decay: make e^{−C1 (w − w0)} uniform; ∫ e^{−C1(w−w0)} q(w) dw = (mass / C1) ∫_0^1 q(w(s)) ds.
  const double mass = -std::expm1(-c1_dw);  // 1 − e^{−C1 Δw}, in (0, 1]
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
    const double s = 0.5 * (rule.nodes[i] + 1.0);
    const double w = w0 - std::log1p(-s * mass) / c1;
    const double w2 = w * w;  // cos(2 atan w) = (1 − w²)/(1 + w²)
    sum += 0.5 * rule.weights[i] * phase_value(phase, (1.0 - w2) / (1.0 + w2)) / (1.0 + w2);
  }
  return std::max(0.0, pre * (mass / c1) * sum);
}

}  // namespace brume::airlight

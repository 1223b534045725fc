// Airlight by quadrature of the well-conditioned angle form, adaptive (reference) and fixed-rule (fallback).
#include "brume/airlight/airlight_exact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

double regularised_h(const AirlightRay& ray) {  // the frame paths' regularisation (see airlight_ray.hpp)
  return std::max(ray.dsv * std::sin(std::clamp(ray.gamma, 0.0, kPi)), BRUME_AIRLIGHT_MIN_DISTANCE);
}

namespace {

// sin γ at or below which the light counts as on the view axis (sin(π) in double is 1.2e-16).
constexpr double kOnAxisSine = 1e-15;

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

namespace {

// e^{x} E1(x) for x > 0: std::expint for moderate x, the asymptotic series where e^{−x} underflows.
double exp_e1_scaled(double x) {
  if (x < 600.0) return -std::expint(-x) * std::exp(x);
  double term = 1.0 / x, sum = 0.0;
  for (int k = 1; k <= 12; ++k) {
    sum += term;
    term *= -static_cast<double>(k) / x;
  }
  return sum;
}

// ∫_a^b e^{−c y} / y² dy · e^{c a} for 0 < a < b <= ∞, c >= 0: with E2(x) = e^{−x} − x E1(x),
// ∫_a^b e^{−c y} / y² dy = E2(c a)/a − E2(c b)/b; scaled so that nothing overflows.
double inverse_square_exp_integral_scaled(double a, double b, double c) {
  auto e2_scaled = [](double x) { return x == 0.0 ? 1.0 : 1.0 - x * exp_e1_scaled(x); };  // e^{x} E2(x)
  const double lo = e2_scaled(c * a) / a;
  const double hi = std::isinf(b) ? 0.0 : std::exp(-c * (b - a)) * e2_scaled(c * b) / b;
  return lo - hi;
}

// The view ray on the axis through the light (h = 0): the integrand is 1-D with a fixed scattering angle.
AirlightExact axis_airlight(const AirlightRay& ray, const AirlightPhase& phase, bool light_ahead) {
  const double kt = ray.kt, dsv = ray.dsv, d = ray.length;
  AirlightExact r;
  r.converged = true;
  if (light_ahead) {
    // θ = 0 at every point, d(x) = dsv − x: La = κt p(1) I0 e^{−κt dsv} ∫_0^D dx / (dsv − x)².
    if (d >= dsv) {
      r.value = std::numeric_limits<double>::infinity();  // the light lies on the segment
      return r;
    }
    r.value = kt * phase_value(phase, 1.0) * ray.intensity * std::exp(-kt * dsv) * d / (dsv * (dsv - d));
    return r;
  }
  // Light behind the viewer: θ = π, d(x) = dsv + x, La = κt p(−1) I0 e^{κt dsv} ∫_dsv^{dsv+D} e^{−2 κt y} / y² dy.
  r.value = kt * phase_value(phase, -1.0) * ray.intensity * std::exp(-kt * dsv) *
            inverse_square_exp_integral_scaled(dsv, dsv + d, 2.0 * kt);
  return r;
}

}  // namespace

AirlightExact airlight_exact_detail(const AirlightRay& ray, const AirlightPhase& phase, int max_intervals) {
  AirlightExact res;
  res.converged = true;
  if (ray.kt <= 0.0 || ray.length <= 0.0 || ray.intensity <= 0.0) return res;
  if (ray.dsv <= 0.0) {  // viewer at the light: the light is the ray's first point
    res.value = std::numeric_limits<double>::infinity();
    return res;
  }
  const double gamma = std::clamp(ray.gamma, 0.0, kPi);
  const double h = ray.dsv * std::sin(gamma);
  const double t = ray.dsv * std::cos(gamma);
  // A light within a few ulps of the axis is on it (γ = π in double has sin γ = 1.2e-16): the
  // closed forms differ from the h > 0 integral by O((h / dsv)²) there.
  if (h <= kOnAxisSine * ray.dsv) return axis_airlight(ray, phase, t > 0.0);
  // τ = θ0 + s over s ∈ [0, Δ], Δ = θd − θ0 from one atan2 (no cancellation near the axis), ξ = ξ0 + s/2,
  // ξ0 = γ/2. Everything near ξ = π/2 is written with ψ = π − γ = atan2(h, −t) (exact also for γ → π,
  // where π − γ itself would lose its digits): cos ξ = sin((ψ − s)/2), sin ξ0 = cos(ψ/2), and the
  // exponent −κt dsv − κt h (tan ξ − tan ξ0) with h (tan ξ − tan ξ0) = 2 dsv sin ξ0 sin(s/2) / cos ξ.
  const double psi = std::atan2(h, -t);
  const double delta = std::isinf(ray.length) ? psi : std::atan2(h * ray.length, h * h - t * (ray.length - t));
  if (!(delta > 0.0)) return res;
  const double two_dsv_sin_xi0 = 2.0 * ray.dsv * std::cos(0.5 * psi);
  auto fv = [&](double s, std::span<double, 1> out) {
    const double cos_xi = std::sin(0.5 * (psi - s));
    if (cos_xi <= 0.0) {  // ξ = π/2: the point at infinity
      out[0] = 0.0;
      return;
    }
    const double dw = two_dsv_sin_xi0 * std::sin(0.5 * s) / cos_xi;
    out[0] = std::exp(-ray.kt * (ray.dsv + dw)) * phase_value(phase, -std::cos(psi - s));
  };
  // Closest approach (τ = 0, s = ψ − π/2): the glow's peak.
  const double s_peak = psi - kHalfPi;
  std::array<double, 3> br{};
  std::size_t nb = 0;
  br[nb++] = 0.0;
  if (s_peak > 0.0 && s_peak < delta) br[nb++] = s_peak;
  br[nb++] = delta;
  math::QuadratureOptions opt;
  opt.abs_tol = 0.0;
  opt.rel_tol = 1e-11;
  opt.max_intervals = max_intervals;
  const auto r = math::integrate_adaptive_n<1>(fv, std::span<const double>(br.data(), nb), opt);
  res.value = ray.kt * ray.intensity / h * r.value[0];
  res.converged = r.converged;
  res.abs_error = ray.kt * ray.intensity / h * r.error;
  return res;
}

double airlight_exact(const AirlightRay& ray, const AirlightPhase& phase) {
  const AirlightExact r = airlight_exact_detail(ray, phase);
  return r.converged ? r.value : std::numeric_limits<double>::quiet_NaN();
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
  // ξ1 − ξ0 = (θd − θ0)/2 from one atan2 (x1 − x0 = D/h exactly): no cancellation for short rays.
  const double dtheta = std::isinf(ray.length) ? std::atan2(f.h, -f.t)
                                               : std::atan2(f.h * ray.length, f.h * f.h - f.t * (ray.length - f.t));
  const bool weak_decay = c1_dw < kFallbackExpMapThreshold || c1 * (1.0 + w0) < kFallbackExpMapScale;
  const double abs_g = std::abs(phase.g);
  if (weak_decay && phase.mode == PhaseMode::kExact && abs_g >= BRUME_AIRLIGHT_FALLBACK_PEAK_G) {
    // δ: distance in θ from the phase peak (θ = 0 for g > 0, θ = π for g < 0) at the eye and at the
    // ray's end, each from its own atan (π − θd: no cancellation); monotone along the ray.
    const bool back = phase.g < 0.0;
    const double delta_a = 2.0 * (back ? std::atan2(1.0, w0) : std::atan(w0));  // π − θ0 = 2 atan(1 / tan ξ0)
    double delta_b = back ? 0.0 : kPi;
    if (!std::isinf(ray.length)) {
      const double dt = ray.length - f.t;
      const double d_end = std::sqrt(f.h * f.h + dt * dt);
      const double back_d = dt > 0.0 ? 2.0 * std::atan2(f.h, d_end + dt) : 2.0 * std::atan2(d_end - dt, f.h);
      delta_b = back ? back_d : kPi - back_d;
    }
    if (std::min(delta_a, delta_b) < BRUME_AIRLIGHT_FALLBACK_PEAK_REACH) {
      // A narrow HG peak within reach of the ray: with δ as above, 1 + g² − 2g cos θ = (1 − |g|)² +
      // 4|g| sin²(δ/2), and δ = w tan z, w = (1 − |g|)/√|g|, makes the phase ≈ (1 − |g|)^{−3} cos³ z:
      // smooth in z, so a fixed rule in z resolves the peak at any g.
      const double width = (1.0 - abs_g) / std::sqrt(abs_g);
      const double z_a = std::atan(delta_a / width);
      // z_b − z_a = atan(w (δ_b − δ_a) / (w² + δ_a δ_b)) with δ_b − δ_a = ∓(θd − θ0) exact: short rays keep their digits.
      const double dz = std::atan2(width * (back ? -dtheta : dtheta), width * width + delta_a * delta_b);
      const double cos_xi0 = back ? std::sin(0.5 * delta_a) : std::cos(0.5 * delta_a);
      const double one_m_g = 1.0 - abs_g;
      double sum = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double z_off = 0.5 * dz * (rule.nodes[i] + 1.0);
        const double z = z_a + z_off;
        const double delta = width * std::tan(z);
        // ξ − ξ0 = ±(δ − δ_a)/2 with tan z − tan z_a = sin(z − z_a)/(cos z cos z_a); cos ξ from δ directly.
        const double off = 0.5 * width * std::sin(back ? -z_off : z_off) / (std::cos(z) * std::cos(z_a));
        const double sh = std::sin(0.5 * delta);
        const double cos_xi = back ? sh : std::cos(0.5 * delta);
        const double dtan = std::sin(off) / std::max(cos_xi * cos_xi0, 1e-300);
        const double d = one_m_g * one_m_g + 4.0 * abs_g * sh * sh;
        const double p = (1.0 - abs_g * abs_g) * math::kInvFourPi / (d * std::sqrt(d));
        const double jacobian = 0.5 * width / (std::cos(z) * std::cos(z));  // dξ/dz
        sum += 0.5 * rule.weights[i] * jacobian * std::exp(-c1 * dtan) * p;
      }
      return std::max(0.0, pre * std::abs(dz) * sum);
    }
  }
  // The exponential map pays only where the decay length 1/C1 is shorter than q's scale (1 + w0).
  if (weak_decay) {
    // The exponent changes little over the ray: uniform rule in ξ, where p(2ξ) is smooth and bounded.
    const double xi0 = std::atan(w0);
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

// Test-side helpers for the airlight suites: reference-case parsing and the brute-force integral along a ray.
//
// The brute force is the physical definition (reference/airlight_point_light.json "conventions"):
//   La = ∫_0^D κt p(θ(x)) I0 e^{−κt d(x)} / d(x)² e^{−κt x} dx, d(x) = |x v − s|,
// integrated in x (a different variable from the code under test, which works in the angle τ),
// with breakpoints around the closest approach and [X, ∞) mapped by x = X + y / (1 − y).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>
#include <nlohmann/json.hpp>

#include "airlight_constants.h"
#include "brume/airlight/airlight_ray.hpp"
#include "brume/math/adaptive_quadrature.hpp"

namespace brume::airlight::test {

inline AirlightRay ray_of(const nlohmann::json& c) {
  AirlightRay r;
  r.dsv = c.at("dsv");
  r.gamma = c.at("gamma");
  r.kt = c.at("kt");
  r.intensity = c.at("I0");
  const auto& d = c.at("D");
  r.length = d.is_string() ? std::numeric_limits<double>::infinity() : d.get<double>();
  return r;
}

// The ray the frame paths (tables, shader) evaluate: where the closest approach h is below
// BRUME_AIRLIGHT_MIN_DISTANCE the light is moved off the ray to h_min, keeping t (their documented
// regularisation). airlight_exact of this ray is what a tabulated value is compared with.
inline AirlightRay frame_regularised(AirlightRay r) {
  const double h = r.dsv * std::sin(r.gamma), t = r.dsv * std::cos(r.gamma);
  if (h >= BRUME_AIRLIGHT_MIN_DISTANCE) return r;
  r.dsv = std::hypot(BRUME_AIRLIGHT_MIN_DISTANCE, t);
  r.gamma = std::atan2(BRUME_AIRLIGHT_MIN_DISTANCE, t);
  return r;
}

// No regularisation: the light is a true point (callers keep h > 0).
inline double brute_force_airlight(const AirlightRay& r, const AirlightPhase& ph, double rel_tol = 1e-10) {
  const double ct = std::cos(r.gamma), h = r.dsv * std::sin(r.gamma), t = r.dsv * ct;
  auto f = [&](double x) {
    const double d = std::sqrt(std::max(r.dsv * r.dsv + x * x - 2.0 * x * r.dsv * ct, 1e-300));
    const double cos_th = (t - x) / d;
    return r.kt * phase_value(ph, cos_th) * r.intensity * std::exp(-r.kt * (d + x)) / (d * d);
  };
  math::QuadratureOptions o;
  o.abs_tol = 0.0;
  o.rel_tol = rel_tol;
  o.max_intervals = 4000;
  const double big = std::isinf(r.length) ? std::max(4.0 * r.dsv, 10.0) + 40.0 / std::max(r.kt, 1e-3) : r.length;
  std::vector<double> br = {0.0};
  for (double k : {-10.0, -1.0, 0.0, 1.0, 10.0}) {
    const double x = t + k * h;
    if (x > 0.0 && x < std::min(big, r.length)) br.push_back(x);
  }
  br.push_back(std::min(big, r.length));
  std::sort(br.begin(), br.end());
  auto fv = [&](double x, std::span<double, 1> out) { out[0] = f(x); };
  double sum = math::integrate_adaptive_n<1>(fv, std::span<const double>(br), o).value[0];
  if (std::isinf(r.length)) {
    auto tail = [&](double y, std::span<double, 1> out) {
      const double x = big + y / (1.0 - y);
      out[0] = y >= 1.0 ? 0.0 : f(x) / ((1.0 - y) * (1.0 - y));
    };
    const std::array<double, 2> tb = {0.0, 1.0};
    sum += math::integrate_adaptive_n<1>(tail, std::span<const double>(tb), o).value[0];
  }
  return sum;
}

// The same physical integral written for rays that pass a hair from the light: in y = x − t (exact
// shift, so y ~ h keeps its digits), d = hypot(h, y), x + d = t + (y + d) with y + d = h²/(d − y) for
// y < 0 (no cancellation), graded breakpoints y = ±h·4^k around the peak, rel_tol 1e-13. Needs h > 0.
inline double brute_force_airlight_near(const AirlightRay& r, const AirlightPhase& ph) {
  const double h = r.dsv * std::sin(r.gamma), t = r.dsv * std::cos(r.gamma);
  auto f = [&](double y) {
    const double d = std::hypot(h, y);
    const double y_plus_d = y >= 0.0 ? y + d : h * h / (d - y);
    return r.kt * phase_value(ph, -y / d) * r.intensity * std::exp(-r.kt * (t + y_plus_d)) / (d * d);
  };
  math::QuadratureOptions o;
  o.abs_tol = 0.0;
  o.rel_tol = 1e-13;
  o.max_intervals = 20000;
  const double y0 = -t;
  const double y1 = std::isinf(r.length) ? std::max(std::abs(t), r.dsv) + 60.0 / r.kt : r.length - t;
  std::vector<double> br = {y0, y1};
  for (double s = h; s < 1e6 * (r.dsv + 1.0); s *= 4.0)
    for (const double y : {-s, s})
      if (y > y0 && y < y1) br.push_back(y);
  if (0.0 > y0 && 0.0 < y1) br.push_back(0.0);
  std::sort(br.begin(), br.end());
  auto fv = [&](double y, std::span<double, 1> out) { out[0] = f(y); };
  double sum = math::integrate_adaptive_n<1>(fv, std::span<const double>(br), o).value[0];
  if (std::isinf(r.length)) {  // [y1, ∞) mapped by y = y1 + z / (1 − z)
    auto tail = [&](double z, std::span<double, 1> out) {
      out[0] = z >= 1.0 ? 0.0 : f(y1 + z / (1.0 - z)) / ((1.0 - z) * (1.0 - z));
    };
    const std::array<double, 2> tb = {0.0, 1.0};
    sum += math::integrate_adaptive_n<1>(tail, std::span<const double>(tb), o).value[0];
  }
  return sum;
}

// Lp,a by brute force: the airlight arriving along every direction ω of the hemisphere about
// `axis` (angle θ from the light direction), weighted by cos^n(ω, axis), integrated in polar
// coordinates about the light direction (γ', φ): the 1/sin γ' of La meets the sin γ' of dω.
inline double brute_force_surface_airlight(double dsp, double kt, double theta, double n, const AirlightPhase& ph) {
  math::QuadratureOptions o;
  o.abs_tol = 1e-15;
  o.rel_tol = 1e-7;
  o.max_intervals = 200;
  auto outer = [&](double gp) {
    const double c0 = std::cos(theta) * std::cos(gp), c1 = std::sin(theta) * std::sin(gp);
    double pm = 3.14159265358979323846;
    if (c1 > 0.0) pm = std::acos(std::clamp(-c0 / c1, -1.0, 1.0));
    if (pm <= 0.0) return 0.0;
    auto inner = [&](double phi) {
      const double c = c0 + c1 * std::cos(phi);
      if (c <= 0.0) return 0.0;
      AirlightRay r{dsp, gp, kt, std::numeric_limits<double>::infinity(), 1.0};
      return brute_force_airlight(r, ph, 1e-9) * std::pow(c, n);
    };
    return 2.0 * math::integrate_adaptive(inner, 0.0, pm, o).value[0] * std::sin(gp);
  };
  // Φ is supported on γ' ∈ (θ − π/2, θ + π/2) and has kinks where the ring of directions at γ'
  // touches the horizon (|θ ± γ'| = π/2, γ' + θ = 3π/2) and at γ' = θ: break there, inside (0, π).
  const double pi = 3.14159265358979323846;
  std::vector<double> br = {1e-12, pi};
  for (const double b : {pi / 2 - theta, theta - pi / 2, pi / 2 + theta, 1.5 * pi - theta, theta})
    if (b > 1e-12 && b < pi && std::abs(b - pi) > 1e-9) br.push_back(b);
  std::sort(br.begin(), br.end());
  br.erase(std::unique(br.begin(), br.end(), [](double x, double y) { return std::abs(x - y) < 1e-12; }), br.end());
  auto fv = [&](double x, std::span<double, 1> out) { out[0] = outer(x); };
  return math::integrate_adaptive_n<1>(fv, std::span<const double>(br), o).value[0];
}

}  // namespace brume::airlight::test

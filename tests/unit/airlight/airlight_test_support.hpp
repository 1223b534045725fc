// Test-side helpers for the airlight suites: reference-case parsing and the brute-force integral along a ray.
//
// The brute force is the physical definition (reference/airlight_point_light.json "conventions"):
//   La = ∫_0^D κt p(θ(x)) I0 e^{−κt d(x)} / d(x)² e^{−κt x} dx, d(x) = |x v − s|,
// integrated in x (a different variable from the code under test, which works in the angle τ),
// with breakpoints around the closest approach and [X, ∞) mapped by x = X + y / (1 − y).
#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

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
  const double pi = 3.14159265358979323846;
  std::vector<double> br = {1e-12, pi / 2 - theta, pi / 2 + theta, pi};
  if (theta > 1e-6) br.push_back(theta);
  std::sort(br.begin(), br.end());
  auto fv = [&](double x, std::span<double, 1> out) { out[0] = outer(x); };
  return math::integrate_adaptive_n<1>(fv, std::span<const double>(br), o).value[0];
}

}  // namespace brume::airlight::test

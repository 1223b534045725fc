// Poisson-weighted multiple scattering of thin segments from a viewing cube.
#include "brume/clouds/cloud_low_density.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/henyey_greenstein.hpp"

namespace brume::clouds {

Result<std::vector<double>> poisson_weights(double D, std::size_t max_order) {
  if (!std::isfinite(D) || D < 0.0)
    return make_error(code(CloudsErrc::invalid_settings), "low density: optical_depth: {} (must be finite and >= 0)", D);
  std::vector<double> q(max_order + 1, 0.0);
  if (D == 0.0) {
    q[0] = 1.0;
    return q;
  }
  const double lnD = std::log(D);
  for (std::size_t i = 0; i <= max_order; ++i) {
    const double x = static_cast<double>(i);
    q[i] = std::exp(-D + x * lnD - std::lgamma(x + 1.0));
  }
  return q;
}

Result<double> hg_convolved(double g, std::size_t order, double cos_theta) {
  if (order == 0) return make_error(code(CloudsErrc::invalid_settings), "low density: order: 0 (the 0-fold convolution is no phase function)");
  if (!(g > -1.0 && g < 1.0)) return make_error(code(CloudsErrc::invalid_settings), "low density: g: {} (must be in (-1, 1))", g);
  if (!(cos_theta >= -1.0 && cos_theta <= 1.0))
    return make_error(code(CloudsErrc::invalid_settings), "low density: cos_theta: {} (must be in [-1, 1])", cos_theta);
  return hg_phase(std::pow(g, static_cast<double>(order)), cos_theta);
}

std::array<double, kDirectionBins> hg_bin_integrals(double g, const glm::dvec3& travel, int subcells) {
  std::array<double, kDirectionBins> out{};
  const auto& bins = direction_bins();
  for (std::size_t j = 0; j < kDirectionBins; ++j) {
    const DirectionBin& b = bins[j];
    const double s0 = equal_angle_boundary(b.s), s1 = equal_angle_boundary(b.s + 1);
    const double t0 = equal_angle_boundary(b.t), t1 = equal_angle_boundary(b.t + 1);
    double sum = 0.0;
    for (int v = 0; v < subcells; ++v) {
      const double c0 = t0 + (t1 - t0) * v / subcells, c1 = t0 + (t1 - t0) * (v + 1) / subcells;
      for (int u = 0; u < subcells; ++u) {
        const double a0 = s0 + (s1 - s0) * u / subcells, a1 = s0 + (s1 - s0) * (u + 1) / subcells;
        const glm::dvec3 w = glm::normalize(cube_face_point(b.face, 0.5 * (a0 + a1), 0.5 * (c0 + c1)));
        sum += cube_face_solid_angle(a0, a1, c0, c1) * hg_phase(g, std::clamp(glm::dot(w, travel), -1.0, 1.0));
      }
    }
    out[j] = sum;
  }
  return out;
}

Result<LowDensityWeights> low_density_weights(double D, double albedo, double g, const glm::dvec3& travel,
                                              const LowDensitySettings& s) {
  if (!(albedo >= 0.0 && albedo <= 1.0))
    return make_error(code(CloudsErrc::invalid_settings), "low density: albedo: {} (must be in [0, 1])", albedo);
  if (!(g > -1.0 && g < 1.0)) return make_error(code(CloudsErrc::invalid_settings), "low density: g: {} (must be in (-1, 1))", g);
  const double len = glm::length(travel);
  if (!std::isfinite(len) || std::abs(len - 1.0) > 1e-6)
    return make_error(code(CloudsErrc::invalid_settings), "low density: travel: length {} (must be a unit vector)", len);
  if (!(s.tail_tolerance > 0.0 && s.tail_tolerance < 1.0))
    return make_error(code(CloudsErrc::invalid_settings), "low density: tail_tolerance: {} (must be in (0, 1))", s.tail_tolerance);
  if (s.max_order < 1) return make_error(code(CloudsErrc::invalid_settings), "low density: max_order: 0 (must be >= 1)");
  if (s.subcells < 1 || s.subcells > 64)
    return make_error(code(CloudsErrc::invalid_settings), "low density: subcells: {} (must be in 1..64)", s.subcells);
  auto q = poisson_weights(D, s.max_order);
  if (!q.ok()) return q.error();
  LowDensityWeights w;
  // The probability of more extinction events than summed so far; stop when it is a small part
  // of the probability of any (thin segments scatter little, but all of it counts).
  const double any = -std::expm1(-D);
  double tail = any;
  double ai = 1.0;
  for (std::size_t i = 1; i <= s.max_order && tail > s.tail_tolerance * any; ++i) {
    ai *= albedo;
    const double weight = (*q)[i] * ai;
    tail -= (*q)[i];
    w.orders = i;
    if (weight == 0.0) continue;
    const auto phase = hg_bin_integrals(std::pow(g, static_cast<double>(i)), travel, s.subcells);
    for (std::size_t j = 0; j < kDirectionBins; ++j) w.bin[j] += weight * phase[j];
    w.scattered += weight;
  }
  return w;
}

std::size_t low_density_orders(double D, const LowDensitySettings& s) {
  auto q = poisson_weights(D, s.max_order);
  if (!q.ok() || D == 0.0) return 0;
  const double any = -std::expm1(-D);
  double tail = any;
  std::size_t orders = 0;
  for (std::size_t i = 1; i <= s.max_order && tail > s.tail_tolerance * any; ++i) {
    tail -= (*q)[i];
    orders = i;
  }
  return orders;
}

Result<std::vector<double>> convolved_cube(const ViewingCube& cube, double g, const glm::dvec3& travel, std::size_t orders,
                                           int subcells) {
  if (!(g > -1.0 && g < 1.0)) return make_error(code(CloudsErrc::invalid_settings), "low density: g: {} (must be in (-1, 1))", g);
  const double len = glm::length(travel);
  if (!std::isfinite(len) || std::abs(len - 1.0) > 1e-6)
    return make_error(code(CloudsErrc::invalid_settings), "low density: travel: length {} (must be a unit vector)", len);
  if (subcells < 1 || subcells > 64)
    return make_error(code(CloudsErrc::invalid_settings), "low density: subcells: {} (must be in 1..64)", subcells);
  // The subcells of hg_bin_integrals once (cosine to travel, solid angle times the bin's
  // radiance), then each order is one pass of phase evaluations over them.
  std::vector<double> mu, weight;
  mu.reserve(kDirectionBins * static_cast<std::size_t>(subcells * subcells));
  weight.reserve(mu.capacity());
  const auto& bins = direction_bins();
  for (std::size_t j = 0; j < kDirectionBins; ++j) {
    const DirectionBin& b = bins[j];
    const double s0 = equal_angle_boundary(b.s), s1 = equal_angle_boundary(b.s + 1);
    const double t0 = equal_angle_boundary(b.t), t1 = equal_angle_boundary(b.t + 1);
    for (int v = 0; v < subcells; ++v) {
      const double c0 = t0 + (t1 - t0) * v / subcells, c1 = t0 + (t1 - t0) * (v + 1) / subcells;
      for (int u = 0; u < subcells; ++u) {
        const double a0 = s0 + (s1 - s0) * u / subcells, a1 = s0 + (s1 - s0) * (u + 1) / subcells;
        const glm::dvec3 w = glm::normalize(cube_face_point(b.face, 0.5 * (a0 + a1), 0.5 * (c0 + c1)));
        mu.push_back(std::clamp(glm::dot(w, travel), -1.0, 1.0));
        weight.push_back(cube_face_solid_angle(a0, a1, c0, c1) * cube.radiance[j]);
      }
    }
  }
  std::vector<double> c(orders, 0.0);
  for (std::size_t i = 1; i <= orders; ++i) {
    const double gi = std::pow(g, static_cast<double>(i));
    double sum = 0.0;
    for (std::size_t k = 0; k < mu.size(); ++k) sum += weight[k] * hg_phase(gi, mu[k]);
    c[i - 1] = sum;
  }
  return c;
}

double apply_weights(const LowDensityWeights& w, const ViewingCube& cube) {
  double sum = 0.0;
  for (std::size_t j = 0; j < kDirectionBins; ++j) sum += w.bin[j] * cube.radiance[j];
  return sum;
}

}  // namespace brume::clouds

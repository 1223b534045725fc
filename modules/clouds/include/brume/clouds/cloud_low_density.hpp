// Low-density segments of the final gather (Max et al. 2004, step 5): light scattered a few times
// inside a thin stretch of cloud, from the radiance around it recorded on a viewing cube.
//
// Along a segment of optical depth D the number of extinction events is Poisson distributed,
// q_i = e^{-D} D^i / i!, and each is a scattering with probability a (the albedo), so exactly i
// scatterings without absorption happen with probability q_i a^i. Treating the segment as short
// against the distances over which the surrounding radiance changes (the paper's model), light
// scattered i times has had its direction spread by the i-fold convolution of the phase function,
// which for Henyey-Greenstein is HG with asymmetry g^i (checked numerically in
// tests/data/reference/hg_convolution.json). The radiance leaving the segment towards the eye,
// travelling along w, is then
//   L_out(w) = sum_{i >= 1} q_i a^i  sum_j L_j  int_{bin j} p_{g^i}(w' . w) dw'
// with L_j the viewing cube's radiance in bin j (the 96 bins of direction_bins.hpp; a bin holds
// the TRAVEL directions w' of the light arriving at the cube's centre). The i = 0 term, e^{-D}
// times the light behind the segment, is the gather's own transmittance and is not included.
//
// How the gather calls it (per low-density segment of a view ray travelling along `w`):
//   1. D = the segment's optical depth; place the viewing cube at the point where half of D is
//      behind (the optical-depth midpoint) and fill ViewingCube::radiance per bin
//      (render_viewing_cube in cloud_viewing_cube.hpp does it from the bake's GatherFields);
//   2. weights = low_density_weights(D, albedo, g, w, settings)  (depends on D, a, g, w only:
//      cache or interpolate it over pixels, the paper's 8/4/2 hierarchy);
//   3. L_segment = apply_weights(weights, cube); add T_front * L_segment to the pixel, where
//      T_front is the transmittance from the eye to the segment's start.
// Pure functions; every input is validated by name.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/direction_bins.hpp"

namespace brume::clouds {

struct ViewingCube {
  // Radiance arriving at the cube's centre, mean over each bin of its travel directions (W m^-2 sr^-1).
  std::array<double, kDirectionBins> radiance{};
};

struct LowDensitySettings {
  // Orders are summed until the Poisson tail beyond them is below this fraction of the
  // probability of any extinction event, 1 - e^{-D}.
  double tail_tolerance = 1e-6;
  std::size_t max_order = 64;
  // Subcells per bin side for the integral of the phase over each bin (midpoint rule on
  // subcells of exact solid angle): a bin is ~20 degrees across and HG with g = 0.85 has its
  // half width at half maximum near 3 degrees, so the bin centre alone would miss the peak.
  int subcells = 12;
};

// q_i = e^{-D} D^i / i! for i = 0..max_order, computed in log space (no overflow or underflow
// trouble for large D or i). Errors: D not finite or < 0.
[[nodiscard]] Result<std::vector<double>> poisson_weights(double optical_depth, std::size_t max_order);

// The i-fold convolution of HG(g) with itself at cos_theta: HG(g^i). i = 0 is not a phase
// function (the identity) and is refused, like |g| >= 1 and cos_theta outside [-1, 1].
[[nodiscard]] Result<double> hg_convolved(double g, std::size_t order, double cos_theta);

// int over each of the 96 bins of p_g(w' . w) dw' (sums to 1 up to the quadrature).
[[nodiscard]] std::array<double, kDirectionBins> hg_bin_integrals(double g, const glm::dvec3& travel, int subcells);

struct LowDensityWeights {
  std::array<double, kDirectionBins> bin{};  // L_out = sum_j bin[j] L_j
  std::size_t orders = 0;                    // scattering orders summed (1..orders)
  double scattered = 0.0;                    // sum_{i=1..orders} q_i a^i: the weights' total
};

// The weights of step 2 above. Errors: D (finite, >= 0), albedo ([0, 1]), g ((-1, 1)), travel
// (finite, unit to 1e-6), settings (tail_tolerance in (0, 1), max_order >= 1, subcells in 1..64).
[[nodiscard]] Result<LowDensityWeights> low_density_weights(double optical_depth, double albedo, double g,
                                                            const glm::dvec3& travel, const LowDensitySettings& s = {});

// sum_j w.bin[j] cube.radiance[j].
[[nodiscard]] double apply_weights(const LowDensityWeights& w, const ViewingCube& cube);

// The number of scattering orders low_density_weights sums for optical depth D (the same tail
// rule; 0 for D = 0). D finite and >= 0 (not checked: the callers' D is a sum of kappa dt).
[[nodiscard]] std::size_t low_density_orders(double optical_depth, const LowDensitySettings& s = {});

// The cube convolved with each order's phase: C_i = sum_j L_j int_{bin j} p_{g^i}(w' . travel) dw'
// for i = 1..orders (element i - 1). The gather interpolates these over pixels (they change slowly
// with the segment's centre and the view direction) and weights them per pixel:
//   apply_weights(low_density_weights(D, a, g, travel), cube) = sum_i q_i a^i C_i.
// Same argument checks as low_density_weights for g, travel and subcells.
[[nodiscard]] Result<std::vector<double>> convolved_cube(const ViewingCube& cube, double g, const glm::dvec3& travel,
                                                         std::size_t orders, int subcells);

}  // namespace brume::clouds

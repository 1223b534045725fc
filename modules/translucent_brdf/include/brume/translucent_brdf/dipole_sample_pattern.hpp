// A fixed pattern of neighbour offsets for an image-space dipole gather, stratified in the radial
// CDF of the dipole: sample j sits at the median radius of the j-th of n equal-mass annuli of
// 2 pi r Rd(r) (truncated at max_radius), at angle j times the golden angle, and carries the area
// of its annulus as weight. The gather  sum_j Rd(r_j) E(x_o + offset_j) weight_j  is then the
// midpoint rule, in the CDF variable, of integral Rd(|x - x_o|) E(x) dA over the disc of max_radius:
// for a uniform E it converges to E dipole_rd_within(max_radius) as n grows (tested; the error
// table is docs/translucent_brdf/energy_vs_samples.md).
#pragma once

#include <vector>

#include "brume/base/error.hpp"
#include "brume/translucent_brdf/dipole.hpp"

namespace brume::translucent_brdf {

struct DipoleSample {
  double dx, dy;   // offset in the tangent plane (length units of the material)
  double radius;   // hypot(dx, dy)
  double weight;   // area of the sample's annulus (length^2)
};

// n >= 1 samples, max_radius > 0 and finite; errors name the parameter.
[[nodiscard]] Result<std::vector<DipoleSample>> dipole_sample_pattern(const DipoleMaterial& m, int n,
                                                                      double max_radius);

// sum_j Rd(r_j) weight_j: the pattern's integral of the kernel against E = 1.
[[nodiscard]] double pattern_kernel_integral(const DipoleCoefficients& c, const std::vector<DipoleSample>& pattern);

}  // namespace brume::translucent_brdf

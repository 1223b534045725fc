// The image-space dipole gather on a flat plane seen head-on, in double: the estimator the
// multiple-scattering pass evaluates, with the plane's irradiance as a function, so its energy can
// be checked against closed forms and quadrature.
//
// Sample k of n aims at radius r_k = dipole_sample_radius((k + 0.5) / n) and angle k times the
// golden angle. It reads the irradiance of the pixel whose centre is nearest the aimed point
// (pixels of side pixel_pitch centred on the gathering point; pitch 0: the aimed point itself),
// rebuilds the distance d_k to that centre, and weighs it by the importance weight of its aim:
//   estimate = (1/n) sum_k Rd(d_k) E(x_k) Rd_total / Rd(r_k).
// For pitch 0 and E uniform every term is E Rd_total / n: the estimate is exact for any n. Pixels
// bias it (d_k != r_k); a non-uniform E makes it converge with n.
#pragma once

#include <functional>

#include "brume/translucent_brdf/dipole.hpp"

namespace brume::translucent_brdf {

// E(x, y): irradiance at tangent-plane offset (x, y) from the gathering point.
using PlaneIrradiance = std::function<double(double x, double y)>;

// Requires n >= 1, pixel_pitch >= 0 and a material with Rd_total > 0.
[[nodiscard]] double plane_gather(const DipoleCoefficients& c, int n, double pixel_pitch, const PlaneIrradiance& e);

}  // namespace brume::translucent_brdf

// The Henyey-Greenstein phase function (per steradian, integrates to 1 over the sphere) and its exact sampling.
#pragma once

#include <cmath>
#include <numbers>

namespace brume::clouds {

// cos_theta: cosine between the incoming and outgoing travel directions.
[[nodiscard]] inline double hg_phase(double g, double cos_theta) {
  const double d = 1.0 + g * g - 2.0 * g * cos_theta;
  return (1.0 - g * g) / (4.0 * std::numbers::pi * d * std::sqrt(d));
}

// The cosine of a scattering angle drawn from HG with u uniform in [0, 1) (inverse CDF).
[[nodiscard]] inline double hg_sample_cos(double g, double u) {
  if (std::abs(g) < 1e-6) return 1.0 - 2.0 * u;
  const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
  const double c = (1.0 + g * g - s * s) / (2.0 * g);
  return c < -1.0 ? -1.0 : (c > 1.0 ? 1.0 : c);
}

}  // namespace brume::clouds

// The stratified, golden-angle dipole gather over a plane, optionally snapped to pixel centres.
#include "brume/translucent_brdf/dipole_plane_gather.hpp"

#include <cmath>

namespace brume::translucent_brdf {

double plane_gather(const DipoleCoefficients& c, int n, double pixel_pitch, const PlaneIrradiance& e) {
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  const double total = dipole_rd_total(c);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = dipole_sample_radius(c, (k + 0.5) / n);
    const double phi = golden * k;
    double x = r * std::cos(phi), y = r * std::sin(phi);
    double d = r;
    if (pixel_pitch > 0.0) {
      x = pixel_pitch * std::round(x / pixel_pitch);
      y = pixel_pitch * std::round(y / pixel_pitch);
      d = std::hypot(x, y);
    }
    sum += dipole_rd(c, d) * e(x, y) * total / dipole_rd(c, r);
  }
  return sum / n;
}

}  // namespace brume::translucent_brdf

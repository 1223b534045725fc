// Photometric <-> radiometric conversion with 683 lm/W (light_units.hpp explains the choice).
#include "brume/assets/light_units.hpp"

#include <algorithm>

namespace brume::assets {

glm::vec3 gltf_to_radiometric(const double colour[3], double photometric) {
  const double scale = photometric / kLumensPerWatt;
  return {static_cast<float>(colour[0] * scale), static_cast<float>(colour[1] * scale),
          static_cast<float>(colour[2] * scale)};
}

void radiometric_to_gltf(glm::vec3 radiometric, double colour[3], double* photometric) {
  const double peak = std::max({double(radiometric.x), double(radiometric.y), double(radiometric.z)});
  if (peak <= 0.0) {
    colour[0] = colour[1] = colour[2] = 1.0;
    *photometric = 0.0;
    return;
  }
  // peak * 683 needs 24 + 10 bits: exact in a double, so dividing by 683 on load gives peak back;
  // colour * peak then rounds to the original float (the double error is far below a float ulp).
  for (int i = 0; i < 3; ++i) colour[i] = double(radiometric[i]) / peak;
  *photometric = peak * kLumensPerWatt;
}

}  // namespace brume::assets

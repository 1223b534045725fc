// The translucent-BRDF module's error catalogue (codes tests assert).
//
// Codes 5400-5499: the translucent_brdf row of engine/base's error_ranges.hpp.
#pragma once

#include "brume/base/error.hpp"

namespace brume::translucent_brdf {

#define BRUME_TRANSLUCENT_BRDF_ERRORS(X)                                                              \
  X(bad_material, 5400, "a dipole material parameter (sigma_s', sigma_a, eta) is out of its range")  \
  X(bad_radius, 5401, "a radius or distance is negative or not finite")                             \
  X(bad_sample, 5402, "a random number, sample list or pdf is not valid")                           \
  X(bad_term_input, 5404, "an input of a BRDF-SSS term (direction, weight, radiance) is not valid")  \
  X(tool_input, 5406, "a reference tool's command line or input file is not valid")
BRUME_ERROR_CATALOGUE(TranslucentBrdfErrc, translucent_brdf, BRUME_TRANSLUCENT_BRDF_ERRORS);

}  // namespace brume::translucent_brdf

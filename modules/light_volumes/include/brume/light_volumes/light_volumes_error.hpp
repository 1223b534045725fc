// The light-volume module's error catalogue (codes tests assert).
// Codes 5200-5299: the light_volumes row of engine/base's error_ranges.hpp.
#pragma once

#include "brume/base/error.hpp"

namespace brume::light_volumes {

#define BRUME_LIGHT_VOLUMES_ERRORS(X)                                                        \
  X(bad_interval, 5200, "a lit interval is not [a, b] with 0 <= a <= b, a finite, b a number or inf") \
  X(overlapping_intervals, 5201, "lit intervals overlap or are not sorted")                   \
  X(bad_ray, 5202, "a ray's origin or direction is not finite, or the direction is zero")    \
  X(bad_light, 5203, "a light's position, direction or intensity is not valid")              \
  X(bad_shadow_face, 5204, "a shadow face's resolution, depth texels or matrix are not valid") \
  X(tool_usage, 5208, "the light-volume tool's command line is malformed")                    \
  X(tool_input, 5209, "the light-volume tool's input file is missing, unreadable or invalid")        \
  X(invalid_desc, 5210, "a LightVolumesModuleDesc field is out of range")                           \
  X(unknown_parameter, 5211, "no light-volumes parameter has that name")                             \
  X(missing_input, 5212, "a light-volumes pass lacks a blackboard entry it reads")
BRUME_ERROR_CATALOGUE(LightVolumesErrc, light_volumes, BRUME_LIGHT_VOLUMES_ERRORS);

}  // namespace brume::light_volumes

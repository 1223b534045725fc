// The light-volume module's error catalogue (codes tests assert).
//
// error_ranges.hpp (engine/base) has no light_volumes row yet; until it gets one, the codes live in
// the `tools` row, 9150-9159, which no other catalogue uses.
#pragma once

#include "brume/base/error.hpp"

namespace brume::light_volumes {

#define BRUME_LIGHT_VOLUMES_ERRORS(X)                                                        \
  X(bad_interval, 9150, "a lit interval is not [a, b] with 0 <= a <= b, a finite, b a number or inf") \
  X(overlapping_intervals, 9151, "lit intervals overlap or are not sorted")                   \
  X(bad_ray, 9152, "a ray's origin or direction is not finite, or the direction is zero")    \
  X(bad_light, 9153, "a light's position, direction or intensity is not valid")              \
  X(bad_shadow_face, 9154, "a shadow face's resolution, depth texels or matrix are not valid") \
  X(tool_usage, 9158, "the light-volume tool's command line is malformed")                    \
  X(tool_input, 9159, "the light-volume tool's input file is missing, unreadable or invalid")
BRUME_ERROR_CATALOGUE(LightVolumesErrc, tools, BRUME_LIGHT_VOLUMES_ERRORS);

}  // namespace brume::light_volumes

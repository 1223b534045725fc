// The clouds module's error codes: the 5100-5199 row of the project's error-code ranges.
// Plain ints (make_error(int, ...)); they become a BRUME_ERROR_CATALOGUE once the catalogue
// header is part of engine/base in every checkout.
#pragma once

namespace brume::clouds {

enum class CloudsErrc : int {
  invalid_problem = 5100,           // a diffusion problem (PROBLEM.json, BoxProblem) field is missing or out of range
  invalid_cloud_input = 5101,       // a cloud diffusion input field is out of range
  invalid_medium = 5102,            // a CloudMedium field (or the scene volume/grid it comes from) is out of range
  invalid_lighting = 5103,          // a CloudLighting field (sun, sky, up) is out of range
  invalid_camera = 5104,            // a CloudCamera field is out of range
  invalid_settings = 5105,          // a pipeline or path-tracer setting is out of range
  singular_system = 5110,           // the diffusion system has no unique solution
  coarsest_level_too_large = 5111,  // multigrid cannot coarsen the grid to a directly solvable size
};

[[nodiscard]] constexpr int code(CloudsErrc e) { return static_cast<int>(e); }

}  // namespace brume::clouds

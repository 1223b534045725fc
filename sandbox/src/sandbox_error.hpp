// Error codes of the sandbox's own checks: the user's command line and its --set assignments.
#pragma once

#include "brume/base/error_catalogue.hpp"

namespace brume::sandbox {

// X(name, code, description); the sandbox's row of brume/base/error_ranges.hpp is 9000-9099.
#define BRUME_SANDBOX_ERRORS(X)                                                                 \
  X(usage, 9000, "a flag or its value is malformed")                                           \
  X(unknown_parameter, 9001, "--set names no parameter the sandbox lists")                     \
  X(bad_parameter_value, 9002, "--set gives a value the parameter rejects")                    \
  X(no_parameter_target, 9003, "the parameter exists but this scene has nothing it applies to") \
  X(unknown_scene, 9010, "the scene is neither a procedural scene nor a .gltf/.glb file")      \
  X(io, 9011, "an output file or directory could not be written")                             \
  X(bad_frame, 9012, "a captured frame holds a NaN or infinite pixel, or GL reported an error")  \
  X(invalid_parameter_list, 9020, "a module lists a parameter twice or outside its name prefix")
BRUME_ERROR_CATALOGUE(SandboxErrc, sandbox, BRUME_SANDBOX_ERRORS);

[[nodiscard]] constexpr int code(SandboxErrc e) { return static_cast<int>(e); }

// Errors the user fixes by changing the command line (main exits 2 for them, 1 for the rest).
[[nodiscard]] constexpr bool is_usage_error(int error_code) {
  return error_code >= code(SandboxErrc::usage) && error_code <= code(SandboxErrc::no_parameter_target);
}

}  // namespace brume::sandbox

// The airlight GLSL embedded in the library (resolved #includes), for whoever builds GL programs from it.
#pragma once

#include <string_view>

namespace brume::airlight {

// airlight_eval.comp: evaluates La (kind 0) or Lp (kind 1) on a sample buffer; see its header comment.
[[nodiscard]] std::string_view airlight_eval_compute_source();

}  // namespace brume::airlight

// Error codes of engine/render (renderer and pass descs, extraction, module kit), stable for tests.
#pragma once

#include "brume/base/error_catalogue.hpp"

namespace brume::render {

// X(name, code, description); the render row of brume/base/error_ranges.hpp is 4200-4299.
#define BRUME_RENDER_ERRORS(X)                                                                  \
  X(invalid_desc, 4200, "a RendererDesc, pass desc or table desc field is out of range")       \
  X(invalid_scene, 4201, "the ECS scene cannot be extracted (broken parent chain, no camera)") \
  X(frame_view_mismatch, 4202, "a FrameView does not match the renderer it is given to")       \
  X(duplicate_module, 4203, "a module with this name is already added")                        \
  X(unsupported_format, 4204, "a format has no equivalent on the other side (graph, RHI)")     \
  X(missing_input, 4205, "a pass input (blackboard entry, texture) is absent or not live")     \
  X(invalid_parameter, 4206, "a module parameter value is outside its valid range")
BRUME_ERROR_CATALOGUE(RenderErrc, render, BRUME_RENDER_ERRORS);

}  // namespace brume::render

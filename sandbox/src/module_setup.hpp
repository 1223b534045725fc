// add_sandbox_modules: the technique modules the sandbox enables, in the order their passes run.
#pragma once

#include "brume/base/error.hpp"
#include "brume/render/renderer.hpp"

namespace brume::sandbox {

[[nodiscard]] Status add_sandbox_modules(render::Renderer& renderer);

}  // namespace brume::sandbox

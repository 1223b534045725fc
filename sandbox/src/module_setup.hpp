// make_sandbox_modules: the technique modules the sandbox enables, in the order their passes run.
#pragma once

#include <memory>
#include <vector>

#include "brume/render/render_module.hpp"

namespace brume::sandbox {

// New, not yet initialised modules (cheap: init() does the GPU work).
[[nodiscard]] std::vector<std::unique_ptr<render::RenderModule>> make_sandbox_modules();

}  // namespace brume::sandbox

// make_sandbox_modules: the technique modules the sandbox enables, in the order their passes run.
#pragma once

#include <memory>
#include <vector>

#include "brume/render/render_module.hpp"

namespace brume::sandbox {

struct SandboxModuleOptions {
  // Tests that check parameters reaching the frame, not table accuracy, use small airlight tables:
  // the full-size ones dominate a null-device session's start-up.
  bool small_airlight_tables = false;
};

// New, not yet initialised modules (cheap: init() does the GPU work). Tests take this same list,
// so the sandbox's module order and defaults have one definition.
[[nodiscard]] std::vector<std::unique_ptr<render::RenderModule>> make_sandbox_modules(const SandboxModuleOptions& options = {});

}  // namespace brume::sandbox

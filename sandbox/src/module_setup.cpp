// The sandbox's module list (the airlight module joins here once it exists).
#include "module_setup.hpp"

namespace brume::sandbox {

Status add_sandbox_modules(render::Renderer& renderer) {
  (void)renderer;
  return {};
}

}  // namespace brume::sandbox

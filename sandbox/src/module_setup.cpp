// The sandbox's module list, in the order their passes run.
#include "module_setup.hpp"

#include <memory>

#include "brume/airlight/airlight_module.hpp"

namespace brume::sandbox {

Status add_sandbox_modules(render::Renderer& renderer) {
  BRUME_TRY(renderer.add_module(std::make_unique<airlight::AirlightModule>()));
  return {};
}

}  // namespace brume::sandbox

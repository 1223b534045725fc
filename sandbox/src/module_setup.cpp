// The sandbox's module list, in the order their passes run.
#include "module_setup.hpp"

#include "brume/airlight/airlight_module.hpp"
#include "brume/clouds/clouds_module.hpp"
#include "brume/sslpv/sslpv_module.hpp"

namespace brume::sandbox {

std::vector<std::unique_ptr<render::RenderModule>> make_sandbox_modules() {
  std::vector<std::unique_ptr<render::RenderModule>> modules;
  modules.push_back(std::make_unique<airlight::AirlightModule>());
  modules.push_back(std::make_unique<clouds::CloudsModule>());
  modules.push_back(std::make_unique<sslpv::SslpvModule>());
  return modules;
}

}  // namespace brume::sandbox

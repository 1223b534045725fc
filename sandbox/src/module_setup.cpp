// The sandbox's module list, in the order their passes run.
#include "module_setup.hpp"

#include "brume/airlight/airlight_module.hpp"
#include "brume/clouds/clouds_module.hpp"
#include "brume/light_volumes/light_volumes_module.hpp"
#include "brume/sslpv/sslpv_module.hpp"
#include "brume/translucent_brdf/translucent_brdf_module.hpp"

namespace brume::sandbox {

std::vector<std::unique_ptr<render::RenderModule>> make_sandbox_modules(const SandboxModuleOptions& options) {
  std::vector<std::unique_ptr<render::RenderModule>> modules;
  // First: its compose scales the core's surface radiance (lambda1) before airlight-surface adds to it.
  modules.push_back(std::make_unique<translucent_brdf::TranslucentBrdfModule>());
  airlight::AirlightModuleDesc airlight_desc;
  if (options.small_airlight_tables) {
    airlight_desc = {.h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3};
  }
  modules.push_back(std::make_unique<airlight::AirlightModule>(airlight_desc));
  // After the airlight: adds the shadowed lights' in-scatter onto its T * SceneColor + La. Off until
  // --set light-volumes.enabled=true: on llvmpipe it costs seconds a frame in the lamp-lit scenes.
  modules.push_back(std::make_unique<light_volumes::LightVolumesModule>(light_volumes::LightVolumesModuleDesc{.enabled = false}));
  modules.push_back(std::make_unique<clouds::CloudsModule>());
  modules.push_back(std::make_unique<sslpv::SslpvModule>());
  return modules;
}

}  // namespace brume::sandbox

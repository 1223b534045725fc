// Assembles the catalogue from the core sets and the modules' ParameterSets.
#include "sandbox_parameters.hpp"

#include <algorithm>

#include "core_parameters.hpp"
#include "module_setup.hpp"

namespace brume::sandbox {

Result<ParameterCatalog> make_sandbox_catalog(SandboxSettings& settings,
                                              std::function<scene::ParticipatingMedium*()> medium,
                                              const std::string& scene_name,
                                              const std::vector<render::RenderModule*>& modules) {
  ParameterCatalog c;
  BRUME_TRY(c.add_owned("view", make_view_parameters(settings)));
  BRUME_TRY(c.add_owned("medium", make_medium_parameters(std::move(medium), scene_name)));
  for (render::RenderModule* m : modules) {
    const std::string name(m->name());
    auto it = std::find_if(settings.modules.begin(), settings.modules.end(),
                           [&](const ModuleSwitch& s) { return s.module == name; });
    if (it == settings.modules.end()) it = settings.modules.insert(settings.modules.end(), ModuleSwitch{name, true});
    const auto index = static_cast<std::size_t>(it - settings.modules.begin());
    render::ParameterSet* own = m->parameters();
    // A module that lists its own `<module>.enabled` switches itself; the renderer's switch then
    // stays on.
    const bool own_switch = own != nullptr && render::find_parameter(own->parameter_infos(), name + ".enabled") != nullptr;
    if (!own_switch) BRUME_TRY(c.add_owned(name, make_module_switch(settings, index)));
    if (own != nullptr) BRUME_TRY(c.add(name, *own, name + "."));
  }
  return c;
}

Result<std::unique_ptr<DetachedParameters>> DetachedParameters::create(float exposure) {
  auto d = std::unique_ptr<DetachedParameters>(new DetachedParameters());
  d->settings_.exposure = exposure;
  d->modules_ = make_sandbox_modules();
  std::vector<render::RenderModule*> modules;
  for (auto& m : d->modules_) modules.push_back(m.get());
  scene::ParticipatingMedium* medium = &d->medium_;
  auto c = make_sandbox_catalog(d->settings_, [medium] { return medium; }, "", modules);
  BRUME_TRY(c);
  d->catalog_ = std::move(c).value();
  return d;
}

}  // namespace brume::sandbox

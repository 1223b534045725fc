// The sandbox's parameter catalogue: view, medium, then per module its switch and its own
// ParameterSet. Built the same way for a running session and, with stand-in state, for --help
// and for checking --set before any scene or device is loaded, so both list the same names.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "brume/render/render_module.hpp"
#include "brume/scene/participating_medium.hpp"
#include "parameter_catalog.hpp"
#include "sandbox_settings.hpp"

namespace brume::sandbox {

// `settings.modules` gets one switch per module (enabled) if it does not have them yet.
[[nodiscard]] Result<ParameterCatalog> make_sandbox_catalog(
    SandboxSettings& settings, std::function<scene::ParticipatingMedium*()> medium, const std::string& scene_name,
    const std::vector<render::RenderModule*>& modules);

// The catalogue over stand-ins: default settings, a default medium, fresh uninitialised modules.
// Setting a parameter here checks it exactly as a session would, without touching one.
class DetachedParameters {
 public:
  static Result<std::unique_ptr<DetachedParameters>> create(float exposure);
  [[nodiscard]] ParameterCatalog& catalog() { return catalog_; }

 private:
  DetachedParameters() = default;
  SandboxSettings settings_;
  scene::ParticipatingMedium medium_;
  std::vector<std::unique_ptr<render::RenderModule>> modules_;
  ParameterCatalog catalog_;
};

}  // namespace brume::sandbox

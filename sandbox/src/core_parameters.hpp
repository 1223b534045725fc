// The sandbox's own parameter sets: the view (exposure, wireframe), the scene's medium (checked
// by scene::validate, so --set and the panel report the component's own messages) and one
// `<module>.enabled` switch per module.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "bound_parameters.hpp"
#include "brume/scene/participating_medium.hpp"
#include "sandbox_settings.hpp"

namespace brume::sandbox {

// view.exposure, view.wireframe.
[[nodiscard]] std::unique_ptr<BoundParameters> make_view_parameters(SandboxSettings& settings);

// medium.kappa_t, medium.albedo (every channel), medium.g, medium.phase, medium.legendre_order.
// `target` gives the medium to edit, or nullptr when the scene has none (then setting fails
// with a message naming `scene_name`).
[[nodiscard]] std::unique_ptr<BoundParameters> make_medium_parameters(
    std::function<scene::ParticipatingMedium*()> target, std::string scene_name);

// `<module>.enabled` for settings.modules[index].
[[nodiscard]] std::unique_ptr<BoundParameters> make_module_switch(SandboxSettings& settings, std::size_t index);

}  // namespace brume::sandbox

// An ImGui panel drawn from ParameterInfo alone: sliders for numbers and integers, checkboxes
// for booleans, combos for choices; every edit goes through ParameterSet::set_parameter.
#pragma once

#include <string>

#include "brume/render/module_parameters.hpp"

namespace brume::sandbox {

// Draws one widget per parameter of `set`; the last rejected edit's message is kept in `error`
// and shown under the widgets (cleared by the next accepted edit).
void draw_parameter_set(render::ParameterSet& set, std::string& error);

// Sliders are logarithmic where the range spans two decades or more above zero.
[[nodiscard]] bool logarithmic_slider(const render::ParameterInfo& info);

}  // namespace brume::sandbox

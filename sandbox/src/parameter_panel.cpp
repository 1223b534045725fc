// Generic parameter widgets: the widget comes from the kind, the range from the info, the value
// from the set's text form.
#include "parameter_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "bound_parameters.hpp"

namespace brume::sandbox {
namespace {

double parse_or(const std::string& text, double fallback) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return end != text.c_str() ? x : fallback;
}

void submit(render::ParameterSet& set, const std::string& name, const std::string& value, std::string& error) {
  if (Status s = set.set_parameter(name, value); !s) error = s.error().message;
  else error.clear();
}

}  // namespace

bool logarithmic_slider(const render::ParameterInfo& info) {
  if (info.min < 0.0 || info.max <= 0.0) return false;
  const double floor = info.kind == render::ParameterInfo::Kind::integer ? 1.0 : 0.1;
  return info.max >= 100.0 * std::max(info.min, floor);
}

void draw_parameter_set(render::ParameterSet& set, std::string& error) {
  using Kind = render::ParameterInfo::Kind;
  for (const render::ParameterInfo& info : set.parameter_infos()) {
    const std::string value = set.parameter_value(info.name);
    // The group header already says "medium" or "airlight": the widget shows the rest.
    const std::string label = info.name.substr(info.name.find('.') + 1);
    const ImGuiSliderFlags flags = logarithmic_slider(info) ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
    ImGui::PushID(info.name.c_str());
    switch (info.kind) {
      case Kind::number: {
        float x = static_cast<float>(parse_or(value, info.min));
        if (ImGui::SliderFloat(label.c_str(), &x, static_cast<float>(info.min), static_cast<float>(info.max),
                               "%.4g", flags | ImGuiSliderFlags_AlwaysClamp))
          submit(set, info.name, format_float(x), error);
        break;
      }
      case Kind::integer: {
        int n = static_cast<int>(parse_or(value, info.min));
        if (ImGui::SliderInt(label.c_str(), &n, static_cast<int>(info.min), static_cast<int>(info.max), "%d",
                             flags | ImGuiSliderFlags_AlwaysClamp))
          submit(set, info.name, std::to_string(n), error);
        break;
      }
      case Kind::boolean: {
        bool b = value == "true";
        if (ImGui::Checkbox(label.c_str(), &b)) submit(set, info.name, render::format_boolean_parameter(b), error);
        break;
      }
      case Kind::choice: {
        int index = 0;
        for (std::size_t i = 0; i < info.choices.size(); ++i)
          if (info.choices[i] == value) index = static_cast<int>(i);
        std::vector<const char*> items;
        for (const std::string& c : info.choices) items.push_back(c.c_str());
        if (ImGui::Combo(label.c_str(), &index, items.data(), static_cast<int>(items.size())))
          submit(set, info.name, info.choices[static_cast<std::size_t>(index)], error);
        break;
      }
    }
    if (!info.help.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info.help.c_str());
    ImGui::PopID();
  }
  if (!error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%s", error.c_str());
}

}  // namespace brume::sandbox

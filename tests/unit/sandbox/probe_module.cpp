// ProbeModule's ParameterSet, written with the shared parsers as a real module would be.
#include "probe_module.hpp"
#include "brume/render/render_error.hpp"

namespace brume::test {

using Kind = render::ParameterInfo::Kind;

std::vector<render::ParameterInfo> ProbeModule::parameter_infos() const {
  return {
      {"probe.gain", Kind::number, 0.5, 4.0, {}, "a number"},
      {"probe.steps", Kind::integer, 1, 64, {}, "an integer"},
      {"probe.mirror", Kind::boolean, 0, 0, {}, "a boolean"},
      {"probe.mode", Kind::choice, 0, 0, {"flat", "ramp", "wave"}, "a choice"},
  };
}

std::string ProbeModule::parameter_value(std::string_view name) const {
  if (name == "probe.gain") return render::format_number_parameter(gain_);
  if (name == "probe.steps") return std::to_string(steps_);
  if (name == "probe.mirror") return render::format_boolean_parameter(mirror_);
  if (name == "probe.mode") return kModes[mode_];
  return {};
}

Status ProbeModule::set_parameter(std::string_view name, std::string_view value) {
  const auto infos = parameter_infos();
  const render::ParameterInfo* info = render::find_parameter(infos, name);
  if (info == nullptr) return make_error(render::RenderErrc::invalid_parameter, "{}: not a probe parameter", name);
  if (name == "probe.gain") {
    auto x = render::parse_number_parameter(*info, value);
    BRUME_TRY(x);
    gain_ = *x;
  } else if (name == "probe.steps") {
    auto n = render::parse_integer_parameter(*info, value);
    BRUME_TRY(n);
    steps_ = *n;
  } else if (name == "probe.mirror") {
    auto b = render::parse_boolean_parameter(*info, value);
    BRUME_TRY(b);
    mirror_ = *b;
  } else {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    mode_ = *i;
  }
  return {};
}

}  // namespace brume::test

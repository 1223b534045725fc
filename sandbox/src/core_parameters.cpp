// View, medium and module-switch parameters over SandboxSettings and the medium component.
#include "core_parameters.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "airlight_constants.h"
#include "sandbox_error.hpp"

namespace brume::sandbox {
namespace {

using render::ParameterInfo;
using Kind = render::ParameterInfo::Kind;

// The medium's offered ranges lie inside what scene::validate accepts; the component check runs
// first, so a physically invalid value gets the component's message and a valid one outside
// the offered range gets the standard range message.
constexpr double kMaxExtinctionPerM = 10.0;
constexpr double kMaxAbsG = 0.99;

Error value_error(std::string_view name, std::string_view value, const Error& cause) {
  return make_error(code(SandboxErrc::bad_parameter_value), "{}: '{}': {}", name, value, cause.message);
}

// One medium field: `parse` turns the text into a value, `apply` writes it into a copy of the
// medium; the copy must pass scene::validate and the info's range before it replaces the target.
template <class T>
BoundParameter medium_entry(ParameterInfo info, std::function<scene::ParticipatingMedium*()> target,
                            std::string scene_name, std::function<Result<T>(std::string_view)> parse,
                            std::function<void(scene::ParticipatingMedium&, T)> apply,
                            std::function<std::string(const scene::ParticipatingMedium&)> show) {
  BoundParameter p;
  p.get = [target, show] {
    const scene::ParticipatingMedium* m = target();
    return m != nullptr ? show(*m) : std::string();
  };
  p.set = [info, target, scene_name, parse, apply](std::string_view value) -> Status {
    scene::ParticipatingMedium* m = target();
    if (m == nullptr)
      return make_error(code(SandboxErrc::no_parameter_target), "{}: '{}': scene '{}' has no participating medium",
                        info.name, value, scene_name);
    auto x = parse(value);
    if (!x) return value_error(info.name, value, x.error());
    scene::ParticipatingMedium candidate = *m;
    apply(candidate, *x);
    if (Status s = scene::validate(candidate); !s) return value_error(info.name, value, s.error());
    if (Status s = render::validate_parameter_value(info, value); !s)
      return Error{code(SandboxErrc::bad_parameter_value), s.error().message};
    *m = candidate;
    return {};
  };
  p.info = std::move(info);
  return p;
}

// Any finite number / any int: the range is left to scene::validate and the info.
Result<double> parse_finite(std::string_view value) {
  double x = 0;
  const char* first = value.data();
  const char* last = first + value.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  auto [end, ec] = std::from_chars(first, last, x);
  if (value.empty() || ec != std::errc{} || end != last || !std::isfinite(x)) return make_error(SandboxErrc::bad_parameter_value, "not a number");
  return x;
}
Result<int> parse_int(std::string_view value) {
  int x = 0;
  const char* first = value.data();
  const char* last = first + value.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  auto [end, ec] = std::from_chars(first, last, x);
  if (value.empty() || ec != std::errc{} || end != last) return make_error(SandboxErrc::bad_parameter_value, "not an integer");
  return x;
}

}  // namespace

std::unique_ptr<BoundParameters> make_view_parameters(SandboxSettings& settings) {
  std::vector<BoundParameter> e;
  e.push_back(bound_number({"view.exposure", Kind::number, 1e-3, 1e6, {},
                            "multiplier of scene radiance (W/(sr m^2)) before tone mapping; each procedural scene opens at its own"},
                           [&settings] { return &settings.exposure; }));
  e.push_back(bound_boolean({"view.wireframe", Kind::boolean, 0, 0, {}, "draw the G-buffer as lines (debug view)"},
                            [&settings] { return &settings.wireframe; }));
  return std::make_unique<BoundParameters>(std::move(e));
}

std::unique_ptr<BoundParameters> make_medium_parameters(std::function<scene::ParticipatingMedium*()> target,
                                                        std::string scene_name) {
  using M = scene::ParticipatingMedium;
  std::vector<BoundParameter> e;
  e.push_back(medium_entry<double>(
      {"medium.kappa_t", Kind::number, 0.0, kMaxExtinctionPerM, {}, "extinction coefficient kappa_t, 1/m, every channel"},
      target, scene_name, parse_finite,
      [](M& m, double x) { m.extinction_per_m = glm::vec3(static_cast<float>(x)); },
      [](const M& m) { return format_float(m.extinction_per_m.x); }));
  e.push_back(medium_entry<double>(
      {"medium.albedo", Kind::number, 0.0, 1.0, {}, "single-scattering albedo sigma_s / kappa_t, every channel"},
      target, scene_name, parse_finite,
      [](M& m, double x) { m.albedo = glm::vec3(static_cast<float>(x)); },
      [](const M& m) { return format_float(m.albedo.x); }));
  e.push_back(medium_entry<double>(
      {"medium.g", Kind::number, -kMaxAbsG, kMaxAbsG, {}, "Henyey-Greenstein asymmetry g (> 0: forward scattering)"},
      target, scene_name, parse_finite,
      [](M& m, double x) { m.g = static_cast<float>(x); }, [](const M& m) { return format_float(m.g); }));
  const ParameterInfo phase{"medium.phase", Kind::choice, 0, 0, {"legendre", "exact"},
                            "phase function: truncated Legendre series (g at run time) or exact HG (tables per g)"};
  e.push_back(medium_entry<int>(
      phase, target, scene_name, [phase](std::string_view v) -> Result<int> {
        auto i = render::parse_choice_parameter(phase, v);
        if (!i) return make_error(SandboxErrc::bad_parameter_value, "not {}", render::describe_parameter_range(phase));
        return i;
      },
      [](M& m, int i) { m.phase_mode = i == 0 ? scene::PhaseMode::legendre : scene::PhaseMode::exact; },
      [](const M& m) { return std::string(m.phase_mode == scene::PhaseMode::legendre ? "legendre" : "exact"); }));
  e.push_back(medium_entry<int>(
      // The component allows more terms than the airlight tables hold; the sandbox's medium
      // feeds the airlight module, so it offers what that module can draw.
      {"medium.legendre_order", Kind::integer, 0, BRUME_AIRLIGHT_MAX_ORDER, {},
       "highest Legendre term N of the phase series (legendre mode)"},
      target, scene_name,
      parse_int,
      [](M& m, int n) { m.legendre_order = n; }, [](const M& m) { return std::to_string(m.legendre_order); }));
  return std::make_unique<BoundParameters>(std::move(e));
}

std::unique_ptr<BoundParameters> make_module_switch(SandboxSettings& settings, std::size_t index) {
  const std::string& module = settings.modules[index].module;
  std::vector<BoundParameter> e;
  e.push_back(bound_boolean({module + ".enabled", Kind::boolean, 0, 0, {},
                             "run the " + module + " module's passes"},
                            [&settings, index] { return &settings.modules[index].enabled; }));
  return std::make_unique<BoundParameters>(std::move(e));
}

}  // namespace brume::sandbox

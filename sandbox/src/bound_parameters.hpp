// BoundParameters: a ParameterSet made of entries that each read and write one value through
// closures, for the sandbox's own parameters (medium, view, module switches), which live in
// plain structs and registry components rather than in a module.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "brume/render/module_parameters.hpp"

namespace brume::sandbox {

struct BoundParameter {
  render::ParameterInfo info;
  std::function<std::string()> get;                  // the text form of the current value
  std::function<Status(std::string_view value)> set;  // parses, validates, stores; nothing on error
};

class BoundParameters final : public render::ParameterSet {
 public:
  explicit BoundParameters(std::vector<BoundParameter> entries) : entries_(std::move(entries)) {}

  [[nodiscard]] std::vector<render::ParameterInfo> parameter_infos() const override;
  // Empty for a name this set does not have.
  [[nodiscard]] std::string parameter_value(std::string_view name) const override;
  Status set_parameter(std::string_view name, std::string_view value) override;

 private:
  std::vector<BoundParameter> entries_;
};

// Entries for the common cases: a float or bool field reached through `target` (called at
// every get/set, so it may follow an object that moves or is replaced).
[[nodiscard]] BoundParameter bound_number(render::ParameterInfo info, std::function<float*()> target);
[[nodiscard]] BoundParameter bound_boolean(render::ParameterInfo info, std::function<bool*()> target);

// The shortest text that reads back as the same float ("0.05", not "0.05000000074505806").
[[nodiscard]] std::string format_float(float value);

}  // namespace brume::sandbox

// ParameterSet: a module's tunable parameters as named, typed, range-checked text values, so a
// host (the sandbox's panels and --set, a game's console) can list and change them without
// knowing the module's type.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::render {

struct ParameterInfo {
  std::string name;  // dotted, lower-case: "airlight.method", "airlight.enabled"
  enum class Kind { number, integer, boolean, choice } kind = Kind::number;
  double min = 0, max = 0;           // inclusive valid range for number/integer
  std::vector<std::string> choices;  // for choice
  std::string help;                  // one line for --help and the panel tooltip
};

class ParameterSet {  // implemented by a module; the sandbox draws panels and --set from it
 public:
  virtual ~ParameterSet() = default;
  [[nodiscard]] virtual std::vector<ParameterInfo> parameter_infos() const = 0;
  [[nodiscard]] virtual std::string parameter_value(std::string_view name) const = 0;  // text form
  virtual Status set_parameter(std::string_view name, std::string_view value) = 0;  // validated; error names parameter and value
};

// Parsers for the text form of each kind, with the standard messages. Each error names the
// parameter and the rejected value ("airlight.order: 'x' is not an integer in [0, 15]").
// Booleans accept true/false, 1/0, on/off, yes/no.
[[nodiscard]] Result<double> parse_number_parameter(const ParameterInfo& info, std::string_view value);
[[nodiscard]] Result<int> parse_integer_parameter(const ParameterInfo& info, std::string_view value);
[[nodiscard]] Result<bool> parse_boolean_parameter(const ParameterInfo& info, std::string_view value);
// The index of `value` in info.choices.
[[nodiscard]] Result<int> parse_choice_parameter(const ParameterInfo& info, std::string_view value);

// Checks `value` against the kind and range of `info` without keeping it.
[[nodiscard]] Status validate_parameter_value(const ParameterInfo& info, std::string_view value);

// Text forms that the parsers read back exactly: shortest round-trip decimal for numbers,
// "true"/"false" for booleans.
[[nodiscard]] std::string format_number_parameter(double value);
[[nodiscard]] std::string format_boolean_parameter(bool value);

// "number in [0.01, 10]", "integer in [0, 15]", "boolean", "one of exact|tabulated": for --help.
[[nodiscard]] std::string describe_parameter_range(const ParameterInfo& info);

// The entry of `infos` named `name`, or nullptr.
[[nodiscard]] const ParameterInfo* find_parameter(const std::vector<ParameterInfo>& infos, std::string_view name);

}  // namespace brume::render

// ParameterCatalog: every parameter the sandbox offers, grouped as the panels show them (view,
// medium, then one group per module), looked up by name for --set, --help and the panels.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "brume/render/module_parameters.hpp"

namespace brume::sandbox {

struct ParameterGroup {
  std::string title;                        // "view", "medium", or a module's name
  std::vector<render::ParameterSet*> sets;  // in panel order
};

// One `--set NAME=VALUE`.
struct ParameterAssignment {
  std::string name;
  std::string value;
};

// "NAME=VALUE" with a non-empty name; the error quotes the text.
[[nodiscard]] Result<ParameterAssignment> parse_assignment(std::string_view text);

class ParameterCatalog {
 public:
  // Adds `set` to the group `title` (created at the end if new). Every name must be unique in
  // the catalogue and, when `prefix` is not empty, start with it ("airlight.").
  Status add(std::string_view title, render::ParameterSet& set, std::string_view prefix = {});
  // As add(), and the catalogue keeps `set` alive.
  Status add_owned(std::string_view title, std::unique_ptr<render::ParameterSet> set, std::string_view prefix = {});

  [[nodiscard]] const std::vector<ParameterGroup>& groups() const { return groups_; }
  [[nodiscard]] std::vector<render::ParameterInfo> infos() const;
  // The set that lists `name`, or nullptr.
  [[nodiscard]] render::ParameterSet* find(std::string_view name) const;

  // The value's text form; an error for an unknown name.
  [[nodiscard]] Result<std::string> value(std::string_view name) const;
  // Validated by the set that owns the name; errors name the parameter and the value.
  Status set(std::string_view name, std::string_view value);
  // In order; stops at the first error.
  Status apply(const std::vector<ParameterAssignment>& assignments);

 private:
  std::vector<ParameterGroup> groups_;
  std::vector<std::unique_ptr<render::ParameterSet>> owned_;
};

}  // namespace brume::sandbox

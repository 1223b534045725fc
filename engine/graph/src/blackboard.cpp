// Blackboard lookups that need no template: by-name search and the missing-entry error.
#include "brume/graph/blackboard.hpp"

namespace brume::graph {

const Blackboard::Entry* Blackboard::find_entry(const void* k, std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.key == k || (!name.empty() && e.name == name)) return &e;
  return nullptr;
}

Error Blackboard::missing(std::string_view name) {
  return make_error(code(GraphErrc::kBlackboardMissing),
                    "blackboard: no entry '{}' (no pass published it this frame)", name);
}

}  // namespace brume::graph

// Blackboard: named, typed entries through which modules hand each other frame-graph resources.
#pragma once

#include <any>
#include <concepts>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/graph_error.hpp"

namespace brume::graph {

// An entry type names itself: `struct SceneDepth { static constexpr std::string_view
// kBlackboardName = "scene-depth"; TextureHandle depth; };`. One entry per type per frame.
template <class T>
concept BlackboardEntry = std::copy_constructible<T> && requires {
  { T::kBlackboardName } -> std::convertible_to<std::string_view>;
};

class Blackboard {
 public:
  // kBlackboardDuplicate when an entry of this type, or another type with the same name, exists.
  template <BlackboardEntry T>
  Status add(T value) {
    if (const Entry* e = find_entry(key<T>(), T::kBlackboardName)) {
      return make_error(code(GraphErrc::kBlackboardDuplicate),
                        "blackboard: entry '{}' added twice{}", T::kBlackboardName,
                        e->key == key<T>() ? "" : " (by two different types)");
    }
    entries_.push_back(Entry{key<T>(), T::kBlackboardName, std::any(std::move(value))});
    return {};
  }

  // Overwrites an existing entry (e.g. after a pass wrote a new version); kBlackboardMissing if absent.
  template <BlackboardEntry T>
  Status replace(T value) {
    T* slot = find_mutable<T>();
    if (slot == nullptr) return missing(T::kBlackboardName);
    *slot = std::move(value);
    return {};
  }

  // A copy of the entry, or kBlackboardMissing naming it.
  template <BlackboardEntry T>
  [[nodiscard]] Result<T> get() const {
    if (const T* v = find<T>()) return *v;
    return missing(T::kBlackboardName);
  }

  // nullptr when absent (for optional inputs).
  template <BlackboardEntry T>
  [[nodiscard]] const T* find() const {
    const Entry* e = find_entry(key<T>(), {});
    return e == nullptr ? nullptr : std::any_cast<T>(&e->value);
  }

  template <BlackboardEntry T>
  [[nodiscard]] bool contains() const {
    return find<T>() != nullptr;
  }

  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  void clear() { entries_.clear(); }

 private:
  struct Entry {
    const void* key;
    std::string_view name;
    std::any value;
  };

  // One address per type, identical in every translation unit (inline variable).
  template <class T>
  static inline const char kKey = 0;
  template <class T>
  static const void* key() {
    return &kKey<T>;
  }

  template <class T>
  T* find_mutable() {
    for (Entry& e : entries_)
      if (e.key == key<T>()) return std::any_cast<T>(&e.value);
    return nullptr;
  }
  // By type, or (when name is not empty) by name.
  [[nodiscard]] const Entry* find_entry(const void* k, std::string_view name) const;
  [[nodiscard]] static Error missing(std::string_view name);

  std::vector<Entry> entries_;
};

}  // namespace brume::graph

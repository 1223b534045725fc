// Storage<T>: one component type's sparse set (entity index -> dense position) with packed values and hooks.
//
// Layout: sparse_[entity.index] is the dense position or kNone; entities_[p] and values_[p] are
// the p-th packed entity and its component. Removal swaps the last element into the hole, so
// iteration order changes on removal, and references into the storage are invalidated by any
// emplace of the same type (the packed vector may reallocate).
//
// Iteration guard: while a view or group iterates a storage, emplacing into it asserts, and a
// storage that leads an iteration asserts on any reordering of positions not yet visited. That
// makes the rules in README.md ("Mutation during iteration") enforced, not just documented.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "brume/base/assert.hpp"
#include "brume/ecs/entity.hpp"

namespace brume::ecs {

class Registry;
class GroupData;

class StorageBase {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  StorageBase() = default;
  StorageBase(const StorageBase&) = delete;
  StorageBase& operator=(const StorageBase&) = delete;
  virtual ~StorageBase() = default;

  [[nodiscard]] bool contains(Entity e) const {
    return e.index < sparse_.size() && sparse_[e.index] != kNone &&
           entities_[sparse_[e.index]] == e;
  }
  [[nodiscard]] std::uint32_t size() const { return static_cast<std::uint32_t>(entities_.size()); }
  [[nodiscard]] std::uint32_t position(Entity e) const { return sparse_[e.index]; }
  [[nodiscard]] const Entity* entities() const { return entities_.data(); }
  // entities()[p].index, packed on its own: a view's lookup loop reads 4 bytes per entity, not 8.
  [[nodiscard]] const std::uint32_t* indices() const { return indices_.data(); }
  // Indexed by entity index; sized to the registry's entity capacity, so lookups need no bounds check.
  [[nodiscard]] const std::uint32_t* sparse() const { return sparse_.data(); }
  [[nodiscard]] GroupData* group() const { return group_; }

  // Calls the destroy hooks, then removes; false if e has no such component.
  virtual bool remove(Registry& registry, Entity e) = 0;
  // Removes every component without calling hooks (registry teardown after hooks ran).
  virtual void clear_silently() = 0;

  // Internal (Registry, View, Group).
  void grow_sparse(std::uint32_t capacity) {
    if (sparse_.size() < capacity) sparse_.resize(capacity, kNone);
  }
  void set_group(GroupData* g) { group_ = g; }
  void swap_positions(std::uint32_t a, std::uint32_t b) {
    if (a == b) return;
    check_reorder(a);
    check_reorder(b);
    swap_values(a, b);
    std::swap(entities_[a], entities_[b]);
    std::swap(indices_[a], indices_[b]);
    sparse_[entities_[a].index] = a;
    sparse_[entities_[b].index] = b;
  }

  // Iteration guard, driven by View/Group: `first_unvisited_limit` is the lowest position that
  // must stay in place (iteration runs from the back, so everything below it is still to come).
  // The guard state is mutable: read-only views of a registry guard its storages as well,
  // since the callback may still mutate the registry through another reference.
  struct IterationScope {
    const StorageBase* s;
    std::uint32_t saved_limit;
    IterationScope(const StorageBase* storage, bool lead) : s(storage), saved_limit(storage->keep_below_) {
      ++s->iterating_;
      if (lead) s->keep_below_ = s->size();
    }
    ~IterationScope() {
      --s->iterating_;
      s->keep_below_ = saved_limit;
    }
    IterationScope(const IterationScope&) = delete;
    IterationScope& operator=(const IterationScope&) = delete;
  };
  // Positions >= p are visited or being visited: the lead calls this before each callback.
  void set_visiting(std::uint32_t p) const { keep_below_ = p; }

 protected:
  virtual void swap_values(std::uint32_t a, std::uint32_t b) = 0;

  void check_emplace() const {
    BRUME_ASSERT(iterating_ == 0,
                 "emplace of a component type that a view or group is iterating (see ecs/README.md)");
  }
  void check_reorder(std::uint32_t p) const {
    BRUME_ASSERT(iterating_ == 0 || p >= keep_below_,
                 "removal or regrouping of a not-yet-visited entity of the storage leading an "
                 "iteration (only the visited entity may lose components; see ecs/README.md)");
  }

  std::vector<std::uint32_t> sparse_;
  std::vector<Entity> entities_;
  std::vector<std::uint32_t> indices_;
  GroupData* group_ = nullptr;
  mutable std::uint32_t iterating_ = 0;
  mutable std::uint32_t keep_below_ = 0;  // while iterating as lead: positions below are unvisited
};

template <class T>
class Storage final : public StorageBase {
  static_assert(std::is_move_constructible_v<T>, "components must be move-constructible");
  static_assert(!std::is_reference_v<T> && !std::is_const_v<T>, "store plain types");

 public:
  using Hook = std::function<void(Registry&, Entity)>;

  template <class... Args>
  T& emplace_raw(Entity e, Args&&... args) {
    check_emplace();
    BRUME_ASSERT(e.index < sparse_.size(), "entity index beyond the registry's capacity");
    BRUME_ASSERT(sparse_[e.index] == kNone, "emplace: the entity already has this component");
    if constexpr (std::is_aggregate_v<T>) {
      values_.push_back(T{std::forward<Args>(args)...});
    } else {
      values_.emplace_back(std::forward<Args>(args)...);
    }
    sparse_[e.index] = static_cast<std::uint32_t>(entities_.size());
    entities_.push_back(e);
    indices_.push_back(e.index);
    return values_.back();
  }

  bool remove(Registry& registry, Entity e) override;  // defined in registry.hpp (needs Registry)

  void clear_silently() override {
    for (Entity e : entities_) sparse_[e.index] = kNone;
    entities_.clear();
    indices_.clear();
    values_.clear();
  }

  // Swap-removes without hooks or group bookkeeping (the caller handled both).
  void erase_raw(Entity e) {
    const std::uint32_t p = sparse_[e.index];
    const std::uint32_t last = size() - 1;
    check_reorder(p);
    if (p != last) {
      move_over(p, last);
      entities_[p] = entities_[last];
      indices_[p] = indices_[last];
      sparse_[entities_[p].index] = p;
    }
    values_.pop_back();
    entities_.pop_back();
    indices_.pop_back();
    sparse_[e.index] = kNone;
  }

  T& at(std::uint32_t p) { return values_[p]; }
  const T& at(std::uint32_t p) const { return values_[p]; }
  T* values() { return values_.data(); }
  const T* values() const { return values_.data(); }

  std::vector<Hook> construct_hooks;
  std::vector<Hook> destroy_hooks;

 private:
  // Only moves are required of T: move-assign when it can, else destroy and move-construct.
  void move_over(std::uint32_t dst, std::uint32_t src) {
    if constexpr (std::is_move_assignable_v<T>) {
      values_[dst] = std::move(values_[src]);
    } else {
      std::destroy_at(&values_[dst]);
      std::construct_at(&values_[dst], std::move(values_[src]));
    }
  }
  void swap_values(std::uint32_t a, std::uint32_t b) override {
    if constexpr (std::is_swappable_v<T>) {
      using std::swap;
      swap(values_[a], values_[b]);
    } else {
      T tmp(std::move(values_[a]));
      std::destroy_at(&values_[a]);
      std::construct_at(&values_[a], std::move(values_[b]));
      std::destroy_at(&values_[b]);
      std::construct_at(&values_[b], std::move(tmp));
    }
  }

  std::vector<T> values_;
  std::uint32_t hook_entity_ = kNone;  // entity index whose destroy hooks are running
};

}  // namespace brume::ecs

// Registry: creates and destroys entities, owns one Storage per component type, hands out views and groups.
//
// Not thread-safe for structural changes (create/destroy/emplace/remove). Scheduled systems may
// read and write component values in parallel as their declared sets allow; see scheduler.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "brume/base/assert.hpp"
#include "brume/ecs/component_id.hpp"
#include "brume/ecs/entity.hpp"
#include "brume/ecs/group.hpp"
#include "brume/ecs/group_data.hpp"
#include "brume/ecs/storage.hpp"
#include "brume/ecs/view.hpp"

namespace brume::ecs {

class Registry {
 public:
  using Hook = std::function<void(Registry&, Entity)>;

  Registry() = default;
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;
  // Destroys every live entity, so destroy hooks release what construct hooks acquired.
  ~Registry() {
    for (std::uint32_t i = 0; i < generations_.size(); ++i)
      if (alive_[i]) destroy(Entity{i, generations_[i]});
  }

  Entity create() {
    std::uint32_t index;
    if (!free_.empty()) {
      index = free_.back();
      free_.pop_back();
    } else {
      index = static_cast<std::uint32_t>(generations_.size());
      BRUME_ASSERT(index != Entity::kInvalidIndex, "entity index space exhausted");
      generations_.push_back(1);  // 0 never names a live entity: a default Entity{} is stale
      alive_.push_back(0);
      if (index >= capacity_) grow(index + 1);
    }
    alive_[index] = 1;
    ++alive_count_;
    return Entity{index, generations_[index]};
  }

  // Removes every component (destroy hooks run first), then retires the handle. False if stale.
  bool destroy(Entity e) {
    if (!valid(e)) return false;
    for (std::size_t id = storages_.size(); id-- > 0;)
      if (storages_[id] && storages_[id]->contains(e)) storages_[id]->remove(*this, e);
    alive_[e.index] = 0;
    ++generations_[e.index];  // every copy of `e` is stale from now on
    free_.push_back(e.index);
    --alive_count_;
    return true;
  }

  [[nodiscard]] bool valid(Entity e) const {
    return e.index < generations_.size() && alive_[e.index] && generations_[e.index] == e.generation;
  }
  [[nodiscard]] std::uint32_t alive() const { return alive_count_; }

  // Constructs T in place (T{args...} for aggregates), then runs T's construct hooks.
  template <class T, class... Args>
  T& emplace(Entity e, Args&&... args) {
    BRUME_ASSERT(valid(e), "emplace on a stale or invalid entity");
    Storage<T>& s = storage<T>();
    s.emplace_raw(e, std::forward<Args>(args)...);
    if (s.group()) s.group()->on_added(e);
    for (const Hook& h : s.construct_hooks) h(*this, e);
    return s.at(s.position(e));
  }

  // Runs T's destroy hooks, then removes T. False (nothing done) if e is stale or lacks T.
  template <class T>
  bool remove(Entity e) {
    if (!valid(e)) return false;
    Storage<T>* s = find<T>();
    return s != nullptr && s->remove(*this, e);
  }

  template <class T>
  [[nodiscard]] bool has(Entity e) const {
    const Storage<T>* s = find<T>();
    return valid(e) && s != nullptr && s->contains(e);
  }

  template <class T>
  T& get(Entity e) {
    T* p = try_get<T>(e);
    BRUME_ASSERT(p != nullptr, "get<T>: stale entity or missing component (use try_get)");
    return *p;
  }
  template <class T>
  const T& get(Entity e) const {
    const T* p = try_get<T>(e);
    BRUME_ASSERT(p != nullptr, "get<T>: stale entity or missing component (use try_get)");
    return *p;
  }
  template <class T>
  T* try_get(Entity e) {
    Storage<T>* s = find<T>();
    return valid(e) && s && s->contains(e) ? &s->at(s->position(e)) : nullptr;
  }
  template <class T>
  const T* try_get(Entity e) const {
    const Storage<T>* s = find<T>();
    return valid(e) && s && s->contains(e) ? &s->at(s->position(e)) : nullptr;
  }

  // view<A, B>() yields (Entity, A&, B&); view<const A, B>() yields a const A&.
  template <class... Ts>
  View<Ts...> view() {
    return View<Ts...>(storage_for<Ts>()...);
  }
  template <class... Ts>
  View<const Ts...> view() const {
    return View<const Ts...>(find<std::remove_const_t<Ts>>()...);
  }

  // An owning group: entities with all Ts are kept packed first, in the same order, in every Ts
  // storage, so group<A, B>().each(...) is a plain loop over parallel arrays. A type can be owned
  // by one group only; asking again for the same set returns the same group.
  template <class... Ts>
  Group<Ts...> group() {
    static_assert(sizeof...(Ts) >= 2, "a group owns at least two component types");
    std::vector<StorageBase*> owned{&storage<Ts>()...};
    GroupData* existing = owned.front()->group();
    if (existing) {
      BRUME_ASSERT(existing->owned() == owned,
                   "group<Ts...>: a type is already owned by a group of other types");
      return Group<Ts...>(existing, &storage<Ts>()...);
    }
    for (StorageBase* s : owned)
      BRUME_ASSERT(s->group() == nullptr, "group<Ts...>: a type is already owned by another group");
    groups_.push_back(std::make_unique<GroupData>(owned));
    GroupData* g = groups_.back().get();
    for (StorageBase* s : owned) s->set_group(g);
    StorageBase* first = owned.front();
    for (std::uint32_t i = 0; i < first->size(); ++i) g->on_added(first->entities()[i]);
    return Group<Ts...>(g, &storage<Ts>()...);
  }

  // Hooks run after T is constructed on an entity / before it is removed (also by destroy and by
  // ~Registry). A hook may touch other components but must not add or remove T itself.
  template <class T>
  void on_construct(Hook hook) {
    storage<T>().construct_hooks.push_back(std::move(hook));
  }
  template <class T>
  void on_destroy(Hook hook) {
    storage<T>().destroy_hooks.push_back(std::move(hook));
  }

  template <class T>
  Storage<T>& storage() {
    const ComponentId id = component_id<T>();
    if (id >= storages_.size()) storages_.resize(id + 1);
    if (!storages_[id]) {
      storages_[id] = std::make_unique<Storage<T>>();
      storages_[id]->grow_sparse(capacity_);
    }
    return static_cast<Storage<T>&>(*storages_[id]);
  }

 private:
  template <class T>
  StorageFor<T>* storage_for() {
    return &storage<std::remove_const_t<T>>();
  }
  template <class T>
  Storage<T>* find() const {
    const ComponentId id = component_id<T>();
    return id < storages_.size() ? static_cast<Storage<T>*>(storages_[id].get()) : nullptr;
  }
  void grow(std::uint32_t needed) {
    std::uint32_t c = capacity_ < 64 ? 64 : capacity_;
    while (c < needed) c = c > 0x7fffffffu ? 0xffffffffu : c * 2;
    capacity_ = c;
    for (auto& s : storages_)
      if (s) s->grow_sparse(capacity_);
  }

  std::vector<std::uint32_t> generations_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> free_;
  std::uint32_t alive_count_ = 0;
  std::uint32_t capacity_ = 0;  // every storage's sparse array spans this many entity indices
  std::vector<std::unique_ptr<StorageBase>> storages_;  // by component_id
  std::vector<std::unique_ptr<GroupData>> groups_;
};

template <class T>
bool Storage<T>::remove(Registry& registry, Entity e) {
  if (!contains(e)) return false;
  BRUME_ASSERT(hook_entity_ != e.index, "a destroy hook removed the component it was called for");
  const std::uint32_t saved = hook_entity_;
  hook_entity_ = e.index;
  for (const Hook& h : destroy_hooks) h(registry, e);
  hook_entity_ = saved;
  if (group_) group_->on_removing(e);
  erase_raw(e);
  return true;
}

}  // namespace brume::ecs

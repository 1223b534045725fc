// View<Ts...>: iterates the entities that have every component in Ts, handing out (Entity, Ts&...).
//
// The smallest storage leads: its packed array is walked from the back and every other component
// is found through its storage's sparse array (one load and one presence check, no bounds check:
// sparse arrays span the registry's whole entity capacity). const Ts give const references.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <tuple>
#include <type_traits>
#include <utility>

#include "brume/ecs/storage.hpp"

namespace brume::ecs {

template <class T>
using StorageFor =
    std::conditional_t<std::is_const_v<T>, const Storage<std::remove_const_t<T>>, Storage<T>>;

template <class... Ts>
class View {
  static_assert(sizeof...(Ts) >= 1, "a view needs at least one component type");
  static constexpr std::size_t kCount = sizeof...(Ts);

 public:
  // A null storage (a type never emplaced, seen through a const registry) gives an empty view.
  explicit View(StorageFor<Ts>*... storages) : storages_(storages...) {}

  // Calls fn(Entity, Ts&...) or fn(Ts&...) once per matching entity. Mutation rules: README.md.
  template <class Fn>
  void each(Fn&& fn) const {
    each_impl(fn, std::index_sequence_for<Ts...>{});
  }

  // Entities matching the view (walks it: O(size of the smallest storage)).
  [[nodiscard]] std::uint32_t count() const {
    std::uint32_t n = 0;
    each([&](Entity, Ts&...) { ++n; });
    return n;
  }

 private:
  template <class Fn, std::size_t... K>
  void each_impl(Fn& fn, std::index_sequence<K...> seq) const {
    if (((std::get<K>(storages_) == nullptr) || ...)) return;
    const std::array<std::uint32_t, kCount> sizes{std::get<K>(storages_)->size()...};
    std::size_t lead = 0;
    for (std::size_t k = 1; k < kCount; ++k)
      if (sizes[k] < sizes[lead]) lead = k;
    ((lead == K ? (run<K>(fn, seq), true) : false) || ...);
  }

  template <std::size_t L, class Fn, std::size_t... K>
  void run(Fn& fn, std::index_sequence<K...>) const {
    auto* lead = std::get<L>(storages_);
    // Guards make the documented mutation rules assert instead of corrupting the walk.
    std::optional<StorageBase::IterationScope> scopes[kCount];
    ((scopes[K].emplace(std::get<K>(storages_), K == L)), ...);
    const Entity* entities = lead->entities();
    const std::uint32_t* indices = lead->indices();
    const auto values = std::make_tuple(std::get<K>(storages_)->values()...);
    for (std::uint32_t i = lead->size(); i-- > 0;) {
      lead->set_visiting(i);
      const std::uint32_t index = indices[i];
      // sparse() is re-read every step: creating entities in the callback may grow the arrays.
      const std::array<std::uint32_t, kCount> pos{
          (K == L ? i : std::get<K>(storages_)->sparse()[index])...};
      if (((K != L && pos[K] == StorageBase::kNone) || ...)) continue;
      if constexpr (std::is_invocable_v<Fn&, Entity, Ts&...>) {
        fn(entities[i], std::get<K>(values)[pos[K]]...);
      } else {
        fn(std::get<K>(values)[pos[K]]...);
      }
    }
  }

  std::tuple<StorageFor<Ts>*...> storages_;
};

}  // namespace brume::ecs

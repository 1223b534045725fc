// Group<Ts...>: an owning group's typed view; its members sit packed at the front of every owned storage.
#pragma once

#include <cstdint>
#include <optional>
#include <tuple>
#include <utility>

#include "brume/ecs/group_data.hpp"
#include "brume/ecs/storage.hpp"

namespace brume::ecs {

template <class... Ts>
class Group {
  static constexpr std::size_t kCount = sizeof...(Ts);

 public:
  Group(GroupData* data, Storage<Ts>*... storages) : data_(data), storages_(storages...) {}

  [[nodiscard]] std::uint32_t size() const { return data_->size(); }

  // Calls fn(Entity, Ts&...) or fn(Ts&...) for each member: a plain loop over parallel arrays.
  // The same mutation rules as View apply (README.md), enforced on every owned storage.
  template <class Fn>
  void each(Fn&& fn) const {
    run(fn, std::index_sequence_for<Ts...>{});
  }

 private:
  template <class Fn, std::size_t... K>
  void run(Fn& fn, std::index_sequence<K...>) const {
    std::optional<StorageBase::IterationScope> scopes[kCount];
    ((scopes[K].emplace(std::get<K>(storages_), true)), ...);
    const Entity* entities = std::get<0>(storages_)->entities();
    const auto values = std::make_tuple(std::get<K>(storages_)->values()...);
    for (std::uint32_t i = data_->size(); i-- > 0;) {
      (std::get<K>(storages_)->set_visiting(i), ...);
      if constexpr (std::is_invocable_v<Fn&, Entity, Ts&...>) {
        fn(entities[i], std::get<K>(values)[i]...);
      } else {
        fn(std::get<K>(values)[i]...);
      }
    }
  }

  GroupData* data_;
  std::tuple<Storage<Ts>*...> storages_;
};

}  // namespace brume::ecs

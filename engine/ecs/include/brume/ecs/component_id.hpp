// ComponentId: a dense, process-wide number per component type, used to index storages and scheduler sets.
#pragma once

#include <cstdint>
#include <type_traits>

namespace brume::ecs {

using ComponentId = std::uint32_t;

namespace detail {
ComponentId next_component_id();
}

// Numbers are handed out on first use, so they depend on call order: never persist them.
template <class T>
ComponentId component_id() {
  static const ComponentId id = detail::next_component_id();
  return id;
}

template <class T>
ComponentId component_id_of() {
  return component_id<std::remove_cvref_t<T>>();
}

}  // namespace brume::ecs

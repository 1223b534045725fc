// The process-wide counter behind component_id<T>().
#include "brume/ecs/component_id.hpp"

#include <atomic>

namespace brume::ecs::detail {

ComponentId next_component_id() {
  static std::atomic<ComponentId> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace brume::ecs::detail

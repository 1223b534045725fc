// GroupData: the type-erased bookkeeping of an owning group (its storages keep members packed first, same order).
#pragma once

#include <cstdint>
#include <vector>

#include "brume/ecs/storage.hpp"

namespace brume::ecs {

// Invariant: for every owned storage s, positions [0, size) hold exactly the entities that have
// all owned components, and s.entities()[p] is the same entity in every s. A loop over a group is
// therefore a plain structure-of-arrays loop with no lookup.
class GroupData {
 public:
  explicit GroupData(std::vector<StorageBase*> owned) : owned_(std::move(owned)) {}

  [[nodiscard]] std::uint32_t size() const { return size_; }
  [[nodiscard]] const std::vector<StorageBase*>& owned() const { return owned_; }

  // After e gained an owned component: if it now has all of them, move it to the packed front.
  void on_added(Entity e) {
    for (StorageBase* s : owned_)
      if (!s->contains(e)) return;
    if (owned_.front()->position(e) < size_) return;
    for (StorageBase* s : owned_) s->swap_positions(s->position(e), size_);
    ++size_;
  }

  // Before e loses an owned component: if it is a member, move it just past the packed front.
  void on_removing(Entity e) {
    for (StorageBase* s : owned_)
      if (!s->contains(e)) return;
    if (owned_.front()->position(e) >= size_) return;
    --size_;
    for (StorageBase* s : owned_) s->swap_positions(s->position(e), size_);
  }

 private:
  std::vector<StorageBase*> owned_;
  std::uint32_t size_ = 0;
};

}  // namespace brume::ecs

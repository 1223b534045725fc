// SlotPool<T, Tag>: objects addressed by generation-checked handles; freed slots are reused with a new generation.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "brume/base/assert.hpp"
#include "brume/base/handle.hpp"

namespace brume {

template <class T, class Tag>
class SlotPool {
 public:
  using HandleType = Handle<Tag>;

  HandleType insert(T value) {
    std::uint32_t index;
    if (!free_.empty()) {
      index = free_.back();
      free_.pop_back();
    } else {
      index = static_cast<std::uint32_t>(slots_.size());
      slots_.push_back(Slot{});
    }
    Slot& s = slots_[index];
    s.value.emplace(std::move(value));
    return HandleType{index, s.generation};
  }

  // Returns false (and does nothing) for a stale or invalid handle.
  bool erase(HandleType h) {
    if (!contains(h)) return false;
    Slot& s = slots_[h.index];
    s.value.reset();
    ++s.generation;  // every handle to the old occupant is now stale
    free_.push_back(h.index);
    return true;
  }

  [[nodiscard]] bool contains(HandleType h) const {
    return h.index < slots_.size() && slots_[h.index].generation == h.generation &&
           slots_[h.index].value.has_value();
  }

  T* get(HandleType h) { return contains(h) ? &*slots_[h.index].value : nullptr; }
  const T* get(HandleType h) const { return contains(h) ? &*slots_[h.index].value : nullptr; }

  T& at(HandleType h) {
    BRUME_ASSERT(contains(h), "stale or invalid handle");
    return *slots_[h.index].value;
  }

  [[nodiscard]] std::size_t size() const { return slots_.size() - free_.size(); }

  template <class Fn>
  void for_each(Fn&& fn) {
    for (std::uint32_t i = 0; i < slots_.size(); ++i)
      if (slots_[i].value) fn(HandleType{i, slots_[i].generation}, *slots_[i].value);
  }

 private:
  struct Slot {
    std::optional<T> value;
    std::uint32_t generation = 1;  // 0 never names a live slot, so a default Handle{0,0} is stale
  };
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_;
};

}  // namespace brume

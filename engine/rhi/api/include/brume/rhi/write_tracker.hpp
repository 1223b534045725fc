// WriteTracker: which resources hold shader stores that later accesses cannot see yet.
//
// Stores through storage images and storage buffers are incoherent in GL: a later command sees
// them only after a memory barrier whose bits cover that command's kind of access. The device
// keeps one tracker across every submitted list, so a barrier in an earlier list counts and a
// store in an earlier list still needs one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "brume/rhi/types.hpp"

namespace brume::rhi {

class WriteTracker {
 public:
  enum class Kind : std::uint8_t { buffer, texture };
  struct Write {
    Kind kind = Kind::buffer;
    std::uint32_t index = 0;                       // handle index (destroyed resources are forgotten)
    BarrierFlags unsynced = BarrierFlags::none;    // accesses that would not see the store yet
    std::string writer;                            // "'list'[3] dispatch"
  };

  // A store by `writer`: every kind of later access needs a barrier again.
  void record(Kind kind, std::uint32_t index, std::string_view writer);
  // Stores before the barrier become visible to the accesses in `flags`.
  void barrier(BarrierFlags flags);
  // The store that `access` on the resource would not see, or nullptr.
  [[nodiscard]] const Write* unsynced(Kind kind, std::uint32_t index, BarrierFlags access) const;
  void forget(Kind kind, std::uint32_t index);
  [[nodiscard]] bool empty() const { return writes_.empty(); }

 private:
  std::vector<Write> writes_;
};

}  // namespace brume::rhi

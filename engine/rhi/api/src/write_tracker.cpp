// WriteTracker: a short list of resources with stores not yet covered by barriers (usually a handful).
#include "brume/rhi/write_tracker.hpp"

#include <algorithm>

namespace brume::rhi {

void WriteTracker::record(Kind kind, std::uint32_t index, std::string_view writer) {
  for (Write& w : writes_)
    if (w.kind == kind && w.index == index) {
      w.unsynced = BarrierFlags::all;
      w.writer.assign(writer);
      return;
    }
  writes_.push_back({kind, index, BarrierFlags::all, std::string(writer)});
}

void WriteTracker::barrier(BarrierFlags flags) {
  const auto keep = static_cast<BarrierFlags>(~static_cast<std::uint32_t>(flags) & static_cast<std::uint32_t>(BarrierFlags::all));
  for (Write& w : writes_) w.unsynced = w.unsynced & keep;
  std::erase_if(writes_, [](const Write& w) { return !any(w.unsynced); });
}

const WriteTracker::Write* WriteTracker::unsynced(Kind kind, std::uint32_t index, BarrierFlags access) const {
  for (const Write& w : writes_)
    if (w.kind == kind && w.index == index && has(w.unsynced, access)) return &w;
  return nullptr;
}

void WriteTracker::forget(Kind kind, std::uint32_t index) {
  std::erase_if(writes_, [&](const Write& w) { return w.kind == kind && w.index == index; });
}

}  // namespace brume::rhi

// TimerPool: frame-indexed timers over Device::begin_timer/end_timer, recycled once read.
#include "brume/rhi/timer_pool.hpp"

namespace brume::rhi {

TimerPool::~TimerPool() {
  for (auto& [frame, timers] : frames_)
    for (TimerHandle t : timers)
      if (t.valid()) (void)device_.destroy(t);
  for (TimerHandle t : free_) (void)device_.destroy(t);
}

Status TimerPool::begin(std::uint64_t frame, std::uint32_t position) {
  auto& timers = frames_[frame];
  if (timers.size() <= position) timers.resize(position + 1);
  if (!timers[position].valid()) {
    if (free_.empty()) {
      auto t = device_.create_timer(fmt::format("pass-{}", position));
      if (!t) return t.error();
      free_.push_back(*t);
      ++created_;
    }
    timers[position] = free_.back();
    free_.pop_back();
  }
  return device_.begin_timer(timers[position]);
}

Status TimerPool::end(std::uint64_t frame, std::uint32_t position) {
  const auto it = frames_.find(frame);
  if (it == frames_.end() || it->second.size() <= position || !it->second[position].valid())
    return rhi_error(ErrorCode::cmd_timer_state, "TimerPool::end: frame {} position {} was not begun", frame,
                     position);
  return device_.end_timer(it->second[position]);
}

Result<bool> TimerPool::read(std::uint64_t frame, std::span<double> ms) {
  const auto it = frames_.find(frame);
  if (it == frames_.end())
    return rhi_error(ErrorCode::cmd_timer_state, "TimerPool::read: frame {} has no timers", frame);
  std::vector<TimerHandle>& timers = it->second;
  std::vector<std::uint64_t> ns(timers.size(), 0);
  for (std::size_t p = 0; p < timers.size(); ++p) {
    if (!timers[p].valid()) continue;
    auto r = device_.timer_result(timers[p]);
    if (!r) return r.error();
    if (!r->has_value()) return false;
    ns[p] = **r;
  }
  for (std::size_t p = 0; p < ms.size(); ++p) ms[p] = p < ns.size() ? static_cast<double>(ns[p]) * 1e-6 : 0.0;
  for (TimerHandle t : timers)
    if (t.valid()) free_.push_back(t);
  frames_.erase(it);
  return true;
}

}  // namespace brume::rhi

// Framebuffer lookup by physical attachment ids, with idle eviction.
#include "brume/render/framebuffer_cache.hpp"

#include "brume/render/rhi_frame_backend.hpp"

namespace brume::render {

FramebufferCache::~FramebufferCache() {
  for (auto& [key, e] : cache_) (void)device_.destroy(e.fb);
}

std::uint32_t FramebufferCache::request(std::initializer_list<graph::TextureHandle> colors, graph::TextureHandle depth) {
  requests_.push_back(Request{std::vector<graph::TextureHandle>(colors), depth});
  return static_cast<std::uint32_t>(requests_.size() - 1);
}

Status FramebufferCache::realize(const graph::FrameGraph& graph, std::uint64_t frame) {
  resolved_.assign(requests_.size(), rhi::FramebufferHandle{});
  for (std::size_t i = 0; i < requests_.size(); ++i) {
    const Request& r = requests_[i];
    Key key{};
    bool culled = false;
    for (std::size_t c = 0; c < r.colors.size(); ++c) {
      key[c] = graph.resource(r.colors[c]).backend_id;
      culled |= key[c] == 0;
    }
    if (r.depth) {
      key[rhi::kMaxColorTargets] = graph.resource(r.depth).backend_id;
      culled |= key[rhi::kMaxColorTargets] == 0;
    }
    if (culled) continue;
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      rhi::FramebufferDesc d;
      d.name = "graph-framebuffer";
      for (std::size_t c = 0; c < r.colors.size(); ++c) d.colors[c].texture = texture_of(key[c]);
      if (r.depth) d.depth.texture = texture_of(key[rhi::kMaxColorTargets]);
      auto fb = device_.create_framebuffer(d);
      if (!fb) return fb.error();
      it = cache_.emplace(key, Entry{*fb, frame}).first;
    }
    it->second.last_used = frame;
    resolved_[i] = it->second.fb;
  }
  for (auto it = cache_.begin(); it != cache_.end();) {
    if (frame - it->second.last_used > kIdleFrames) {
      (void)device_.destroy(it->second.fb);
      it = cache_.erase(it);
    } else {
      ++it;
    }
  }
  return {};
}

rhi::FramebufferHandle FramebufferCache::get(std::uint32_t ticket) const {
  return ticket < resolved_.size() ? resolved_[ticket] : rhi::FramebufferHandle{};
}

}  // namespace brume::render

// Framebuffer lookup by physical attachment ids, with idle eviction.
#include "brume/render/framebuffer_cache.hpp"

#include "brume/render/rhi_frame_backend.hpp"

namespace brume::render {

FramebufferCache::~FramebufferCache() {
  for (auto& [key, e] : cache_) (void)device_.destroy(e.fb);
}

std::uint32_t FramebufferCache::request(std::initializer_list<graph::TextureHandle> colors, graph::TextureHandle depth) {
  Request r;
  for (const graph::TextureHandle c : colors) r.colors.push_back({c, 0});
  r.depth = {depth, 0};
  requests_.push_back(std::move(r));
  return static_cast<std::uint32_t>(requests_.size() - 1);
}

std::uint32_t FramebufferCache::request_layers(std::initializer_list<AttachmentLayer> colors, AttachmentLayer depth) {
  requests_.push_back(Request{std::vector<AttachmentLayer>(colors), depth});
  return static_cast<std::uint32_t>(requests_.size() - 1);
}

Status FramebufferCache::realize(const graph::FrameGraph& graph, std::uint64_t frame) {
  resolved_.assign(requests_.size(), rhi::FramebufferHandle{});
  for (std::size_t i = 0; i < requests_.size(); ++i) {
    const Request& r = requests_[i];
    Key key{};
    bool culled = false;
    constexpr std::size_t kDepth = rhi::kMaxColorTargets, kLayers = rhi::kMaxColorTargets + 1;
    for (std::size_t c = 0; c < r.colors.size(); ++c) {
      key[c] = graph.resource(r.colors[c].texture).backend_id;
      key[kLayers + c] = r.colors[c].layer;
      culled |= key[c] == 0;
    }
    if (r.depth.texture) {
      key[kDepth] = graph.resource(r.depth.texture).backend_id;
      key[kLayers + kDepth] = r.depth.layer;
      culled |= key[kDepth] == 0;
    }
    if (culled) continue;
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      rhi::FramebufferDesc d;
      d.name = "graph-framebuffer";
      for (std::size_t c = 0; c < r.colors.size(); ++c) d.colors[c] = {.texture = texture_of(key[c]), .layer = r.colors[c].layer};
      if (r.depth.texture) d.depth = {.texture = texture_of(key[kDepth]), .layer = r.depth.layer};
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

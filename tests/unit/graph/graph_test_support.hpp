// Test doubles for the frame graph: an allocator that records every create/destroy and can fail on request.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "brume/graph/frame_graph.hpp"
#include "brume/graph/graph_error.hpp"

namespace brume::graph::test {

// Ids start at 1 and never repeat, so "same id" in a test means "same backend resource".
class RecordingAllocator final : public ResourceAllocator {
 public:
  struct Created {
    ResourceKind kind = ResourceKind::kTexture;
    TextureDesc texture;
    BufferDesc buffer;
    TextureUsage texture_usage = TextureUsage::none;
    BufferUsage buffer_usage = BufferUsage::none;
    std::string name;
    bool alive = true;
  };

  Result<std::uint64_t> create_texture(const TextureDesc& desc, TextureUsage usage, std::string_view name) override {
    if (fail_next) return make_error(graph::GraphErrc::kAllocationFailed, "recording allocator: told to fail ('{}')", name);
    Created c;
    c.kind = ResourceKind::kTexture;
    c.texture = desc;
    c.texture_usage = usage;
    c.name = std::string(name);
    return add(c);
  }
  Result<std::uint64_t> create_buffer(const BufferDesc& desc, BufferUsage usage, std::string_view name) override {
    if (fail_next) return make_error(graph::GraphErrc::kAllocationFailed, "recording allocator: told to fail ('{}')", name);
    Created c;
    c.kind = ResourceKind::kBuffer;
    c.buffer = desc;
    c.buffer_usage = usage;
    c.name = std::string(name);
    return add(c);
  }
  void destroy_texture(std::uint64_t id) override { destroy(id, ResourceKind::kTexture); }
  void destroy_buffer(std::uint64_t id) override { destroy(id, ResourceKind::kBuffer); }

  [[nodiscard]] std::size_t live() const {
    std::size_t n = 0;
    for (const auto& [id, c] : created) n += c.alive ? 1 : 0;
    return n;
  }

  std::map<std::uint64_t, Created> created;
  std::size_t creations = 0;
  std::size_t bad_destroys = 0;  // destroying an unknown, dead or wrong-kind id
  bool fail_next = false;

 private:
  std::uint64_t add(const Created& c) {
    const std::uint64_t id = next_id_++;
    created[id] = c;
    ++creations;
    return id;
  }
  void destroy(std::uint64_t id, ResourceKind kind) {
    auto it = created.find(id);
    if (it == created.end() || !it->second.alive || it->second.kind != kind) {
      ++bad_destroys;
      return;
    }
    it->second.alive = false;
  }
  std::uint64_t next_id_ = 1;
};

// A tiny fixed-seed generator (xorshift64*), so random graphs are the same on every platform.
class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : s_(seed * 0x9E3779B97F4A7C15ull + 1) {}
  std::uint32_t next(std::uint32_t bound) {
    s_ ^= s_ >> 12;
    s_ ^= s_ << 25;
    s_ ^= s_ >> 27;
    return static_cast<std::uint32_t>(((s_ * 0x2545F4914F6CDD1Dull) >> 32) % bound);
  }

 private:
  std::uint64_t s_;
};

struct NoData {};
// Pass data with one texture or one buffer handle, and an execute lambda that records nothing: what
// most graph tests need, since they check compile()'s decisions rather than commands.
struct One {
  TextureHandle t;
};
struct OneBuffer {
  BufferHandle b;
};
inline constexpr auto kNoop = [](const auto&, const PassResources&, ExecuteContext&) {};

}  // namespace brume::graph::test

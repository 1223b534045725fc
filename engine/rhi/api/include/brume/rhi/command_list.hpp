// CommandList: the commands of one pass, recorded on any thread, submitted in order by the device's thread.
//
// Recording never touches the device, so lists of independent passes can be recorded on worker
// threads at once. Nothing is checked while recording: Device::submit validates the whole list
// against the device's resources and capabilities and executes it only when every command is valid.
// Every list starts with nothing bound (no pipeline, buffers, textures, viewport) and must end
// with its passes, debug groups and timers closed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "brume/rhi/commands.hpp"

namespace brume::rhi {

class CommandList {
 public:
  explicit CommandList(std::string_view name = {}) : name_(name) {}

  // Forgets every command, keeps capacity (one list can be reused frame after frame).
  void reset(std::string_view name = {});

  void begin_render_pass(const RenderPassDesc& desc) {
    passes_.push_back(desc);
    add(cmd::BeginRenderPass{static_cast<std::uint32_t>(passes_.size() - 1)});
  }
  void end_render_pass() { add(cmd::EndRenderPass{}); }

  void bind_pipeline(PipelineHandle p) { add(cmd::BindPipeline{p}); }
  void bind_vertex_buffer(std::uint32_t slot, BufferHandle b, std::uint64_t offset = 0) {
    add(cmd::BindVertexBuffer{slot, b, offset});
  }
  void bind_index_buffer(BufferHandle b, IndexType type, std::uint64_t offset = 0) {
    add(cmd::BindIndexBuffer{b, type, offset});
  }
  void bind_uniform_buffer(std::uint32_t slot, BufferHandle b, std::uint64_t offset = 0, std::uint64_t size = 0) {
    add(cmd::BindUniformBuffer{slot, b, offset, size});
  }
  // access: read_only bindings are not writes (no barrier needed before the buffer's next use).
  void bind_storage_buffer(std::uint32_t slot, BufferHandle b, std::uint64_t offset = 0, std::uint64_t size = 0,
                           StorageAccess access = StorageAccess::read_write) {
    add(cmd::BindStorageBuffer{slot, b, offset, size, access});
  }
  void bind_texture(std::uint32_t slot, TextureHandle t, SamplerHandle s) { add(cmd::BindTexture{slot, t, s}); }
  void bind_image(std::uint32_t slot, TextureHandle t, std::uint32_t mip = 0,
                  StorageAccess access = StorageAccess::read_write) {
    add(cmd::BindImage{slot, t, mip, access});
  }
  // Small per-pass parameters: the bytes are copied now and bound as uniform block `slot`.
  void push_uniforms(std::uint32_t slot, std::span<const std::byte> data) {
    add(cmd::PushUniforms{slot, store(data)});
  }
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void push_uniforms(std::uint32_t slot, const T& value) {
    push_uniforms(slot, std::span<const std::byte>(reinterpret_cast<const std::byte*>(&value), sizeof(T)));
  }
  void set_viewport(const Viewport& v) { add(cmd::SetViewport{v}); }

  void draw(std::uint32_t vertex_count, std::uint32_t instance_count = 1, std::uint32_t first_vertex = 0,
            std::uint32_t first_instance = 0) {
    add(cmd::Draw{vertex_count, instance_count, first_vertex, first_instance});
  }
  void draw_indexed(std::uint32_t index_count, std::uint32_t instance_count = 1, std::uint32_t first_index = 0,
                    std::int32_t base_vertex = 0, std::uint32_t first_instance = 0) {
    add(cmd::DrawIndexed{index_count, instance_count, first_index, base_vertex, first_instance});
  }
  void dispatch(std::uint32_t x, std::uint32_t y = 1, std::uint32_t z = 1) { add(cmd::Dispatch{{x, y, z}}); }
  void barrier(BarrierFlags flags) { add(cmd::Barrier{flags}); }

  void update_buffer(BufferHandle b, std::uint64_t offset, std::span<const std::byte> data) {
    add(cmd::UpdateBuffer{b, offset, store(data)});
  }
  void copy_buffer(BufferHandle src, std::uint64_t src_offset, BufferHandle dst, std::uint64_t dst_offset,
                   std::uint64_t size) {
    add(cmd::CopyBuffer{src, src_offset, dst, dst_offset, size});
  }
  void copy_texture(TextureHandle src, const TextureRegion& src_region, TextureHandle dst, std::uint32_t dst_mip = 0,
                    std::uint32_t dst_x = 0, std::uint32_t dst_y = 0, std::uint32_t dst_z = 0) {
    add(cmd::CopyTexture{src, src_region, dst, dst_mip, dst_x, dst_y, dst_z});
  }

  void push_debug_group(std::string_view name) { add(cmd::PushDebugGroup{store(std::as_bytes(std::span(name)))}); }
  void pop_debug_group() { add(cmd::PopDebugGroup{}); }
  void debug_label(std::string_view name) { add(cmd::DebugLabel{store(std::as_bytes(std::span(name)))}); }

  // GPU time between the two points (nesting allowed); read it with Device::timer_result.
  void begin_timer(TimerHandle t) { add(cmd::BeginTimer{t}); }
  void end_timer(TimerHandle t) { add(cmd::EndTimer{t}); }

  [[nodiscard]] std::string_view name() const { return name_; }
  [[nodiscard]] std::span<const Command> commands() const { return commands_; }
  [[nodiscard]] const RenderPassDesc& render_pass(const cmd::BeginRenderPass& c) const { return passes_[c.pass]; }
  [[nodiscard]] std::span<const std::byte> bytes(InlineBytes b) const {
    return std::span<const std::byte>(arena_).subspan(b.offset, b.size);
  }
  [[nodiscard]] std::string_view text(InlineBytes b) const {
    return {reinterpret_cast<const char*>(arena_.data()) + b.offset, b.size};
  }
  [[nodiscard]] std::size_t size() const { return commands_.size(); }
  [[nodiscard]] bool empty() const { return commands_.empty(); }

 private:
  template <class C>
  void add(C&& c) {
    commands_.emplace_back(std::forward<C>(c));
  }
  InlineBytes store(std::span<const std::byte> data);

  std::string name_;
  std::vector<Command> commands_;
  std::vector<RenderPassDesc> passes_;
  std::vector<std::byte> arena_;
};

}  // namespace brume::rhi

// CommandList's byte arena and the command names used by errors and traces.
#include "brume/rhi/command_list.hpp"

#include <cstring>
#include <limits>

#include "brume/base/assert.hpp"

namespace brume::rhi {

void CommandList::reset(std::string_view name) {
  name_ = name;
  commands_.clear();
  passes_.clear();
  arena_.clear();
}

InlineBytes CommandList::store(std::span<const std::byte> data) {
  BRUME_ASSERT(arena_.size() + data.size() < std::numeric_limits<std::uint32_t>::max(),
               "CommandList: more than 4 GiB of inline data");
  const auto offset = static_cast<std::uint32_t>(arena_.size());
  arena_.insert(arena_.end(), data.begin(), data.end());
  return {offset, static_cast<std::uint32_t>(data.size())};
}

namespace {
struct NameOf {
  std::string_view operator()(const cmd::BeginRenderPass&) const { return "begin_render_pass"; }
  std::string_view operator()(const cmd::EndRenderPass&) const { return "end_render_pass"; }
  std::string_view operator()(const cmd::BindPipeline&) const { return "bind_pipeline"; }
  std::string_view operator()(const cmd::BindVertexBuffer&) const { return "bind_vertex_buffer"; }
  std::string_view operator()(const cmd::BindIndexBuffer&) const { return "bind_index_buffer"; }
  std::string_view operator()(const cmd::BindUniformBuffer&) const { return "bind_uniform_buffer"; }
  std::string_view operator()(const cmd::BindStorageBuffer&) const { return "bind_storage_buffer"; }
  std::string_view operator()(const cmd::BindTexture&) const { return "bind_texture"; }
  std::string_view operator()(const cmd::BindImage&) const { return "bind_image"; }
  std::string_view operator()(const cmd::PushUniforms&) const { return "push_uniforms"; }
  std::string_view operator()(const cmd::SetViewport&) const { return "set_viewport"; }
  std::string_view operator()(const cmd::Draw&) const { return "draw"; }
  std::string_view operator()(const cmd::DrawIndexed&) const { return "draw_indexed"; }
  std::string_view operator()(const cmd::Dispatch&) const { return "dispatch"; }
  std::string_view operator()(const cmd::Barrier&) const { return "barrier"; }
  std::string_view operator()(const cmd::UpdateBuffer&) const { return "update_buffer"; }
  std::string_view operator()(const cmd::CopyBuffer&) const { return "copy_buffer"; }
  std::string_view operator()(const cmd::CopyTexture&) const { return "copy_texture"; }
  std::string_view operator()(const cmd::PushDebugGroup&) const { return "push_debug_group"; }
  std::string_view operator()(const cmd::PopDebugGroup&) const { return "pop_debug_group"; }
  std::string_view operator()(const cmd::DebugLabel&) const { return "debug_label"; }
  std::string_view operator()(const cmd::BeginTimer&) const { return "begin_timer"; }
  std::string_view operator()(const cmd::EndTimer&) const { return "end_timer"; }
};
}  // namespace

std::string_view command_name(const Command& c) { return std::visit(NameOf{}, c); }

}  // namespace brume::rhi

// The RHI command set, declared once: what a CommandList records and every backend executes.
//
// Commands are plain data; inline bytes (buffer updates, pushed uniforms, debug names) live in the
// list's byte arena and are referenced by offset, so recording 10k draws does not allocate per draw.
#pragma once

#include <cstdint>
#include <type_traits>
#include <variant>

#include "brume/rhi/types.hpp"

namespace brume::rhi {

// A range [offset, offset + size) of a CommandList's byte arena.
struct InlineBytes {
  std::uint32_t offset = 0;
  std::uint32_t size = 0;
};

namespace cmd {
// The desc lives beside the commands (CommandList::render_pass), keeping every command small.
struct BeginRenderPass { std::uint32_t pass; };
struct EndRenderPass {};
struct BindPipeline { PipelineHandle pipeline; };
struct BindVertexBuffer { std::uint32_t slot; BufferHandle buffer; std::uint64_t offset; };
struct BindIndexBuffer { BufferHandle buffer; IndexType type; std::uint64_t offset; };
// size 0 = from offset to the end of the buffer.
struct BindUniformBuffer { std::uint32_t slot; BufferHandle buffer; std::uint64_t offset; std::uint64_t size; };
struct BindStorageBuffer { std::uint32_t slot; BufferHandle buffer; std::uint64_t offset; std::uint64_t size; StorageAccess access; };
struct BindTexture { std::uint32_t slot; TextureHandle texture; SamplerHandle sampler; };
struct BindImage { std::uint32_t slot; TextureHandle texture; std::uint32_t mip; StorageAccess access; };
struct PushUniforms { std::uint32_t slot; InlineBytes data; };
struct SetViewport { Viewport viewport; };
struct Draw { std::uint32_t vertex_count, instance_count, first_vertex, first_instance; };
struct DrawIndexed { std::uint32_t index_count, instance_count, first_index; std::int32_t base_vertex; std::uint32_t first_instance; };
struct Dispatch { Uint3 groups; };
struct Barrier { BarrierFlags flags; };
struct UpdateBuffer { BufferHandle buffer; std::uint64_t offset; InlineBytes data; };
struct CopyBuffer { BufferHandle src; std::uint64_t src_offset; BufferHandle dst; std::uint64_t dst_offset; std::uint64_t size; };
// Copies src_region of src into dst at (dst_mip, dst_x, dst_y, dst_z); formats must match.
struct CopyTexture { TextureHandle src; TextureRegion src_region; TextureHandle dst; std::uint32_t dst_mip, dst_x, dst_y, dst_z; };
struct PushDebugGroup { InlineBytes name; };
struct PopDebugGroup {};
struct DebugLabel { InlineBytes name; };
struct BeginTimer { TimerHandle timer; };
struct EndTimer { TimerHandle timer; };
}  // namespace cmd

using Command = std::variant<cmd::BeginRenderPass, cmd::EndRenderPass, cmd::BindPipeline, cmd::BindVertexBuffer,
                             cmd::BindIndexBuffer, cmd::BindUniformBuffer, cmd::BindStorageBuffer, cmd::BindTexture,
                             cmd::BindImage, cmd::PushUniforms, cmd::SetViewport, cmd::Draw, cmd::DrawIndexed,
                             cmd::Dispatch, cmd::Barrier, cmd::UpdateBuffer, cmd::CopyBuffer, cmd::CopyTexture,
                             cmd::PushDebugGroup, cmd::PopDebugGroup, cmd::DebugLabel, cmd::BeginTimer, cmd::EndTimer>;

// Small commands keep recording and validation memory-bound work low (10k draws well under 1 MiB).
static_assert(sizeof(Command) <= 72, "a command grew: move its bulky part out of line");

// "begin_render_pass", "draw", ... (used in error messages and traces).
[[nodiscard]] std::string_view command_name(const Command& c);

// ---- executors ----
// A command executor (validation, each backend) is a type with one operator() per command.
// visit_command refuses, at compile time, an executor that lacks a handler for some alternative
// of Command, or that has a catch-all (a template or `auto` parameter would accept a command
// added later and silently do nothing with it).
namespace detail {
struct NotACommand {};
template <class Executor, class Variant>
inline constexpr bool handles_all = false;
template <class Executor, class... Cs>
inline constexpr bool handles_all<Executor, std::variant<Cs...>> = (std::is_invocable_v<Executor&, const Cs&> && ...);
}  // namespace detail

template <class Executor>
inline constexpr bool handles_every_command = detail::handles_all<Executor, Command>;
template <class Executor>
inline constexpr bool has_catch_all_handler = std::is_invocable_v<Executor&, const detail::NotACommand&>;

template <class Executor>
decltype(auto) visit_command(Executor& executor, const Command& c) {
  static_assert(handles_every_command<Executor>,
                "rhi command executor: an operator() is missing for some alternative of rhi::Command");
  static_assert(!has_catch_all_handler<Executor>,
                "rhi command executor: a catch-all operator() would skip unknown commands; give one per command");
  return std::visit(executor, c);
}

}  // namespace brume::rhi

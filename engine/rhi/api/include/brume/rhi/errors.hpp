// The RHI error catalogue: every validation and backend failure has a stable code and a fixed description.
//
// The list is an X-macro expanded by BRUME_ERROR_CATALOGUE (brume/base/error_catalogue.hpp), so the
// enum, the names and the descriptions cannot drift apart. Codes are stable numbers in the RHI's
// row of brume/base/error_ranges.hpp (3000-3099); append new ones, never renumber.
// An Error produced by the RHI carries the code and a message of the form
//   "<where>: <detail> [rhi.<name>]"
// where <where> names the desc field or the command list and command index.
#pragma once

#include <fmt/format.h>

#include <span>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/base/error_catalogue.hpp"

// X(name, code, description)
#define BRUME_RHI_ERRORS(X)                                                                          \
  X(stale_handle, 3001, "a handle is invalid or names a destroyed resource")                        \
  X(unsupported, 3002, "the device's capabilities do not allow this")                               \
  X(buffer_size_zero, 3010, "BufferDesc.size is 0")                                                  \
  X(buffer_usage_none, 3011, "BufferDesc.usage has no flag set")                                    \
  X(buffer_initial_data_size, 3012, "BufferDesc.initial_data is neither empty nor exactly size bytes") \
  X(buffer_range, 3013, "an offset/size range reaches past the end of a buffer")                     \
  X(texture_extent_zero, 3020, "a TextureDesc extent (width, height, depth_or_layers) is 0")        \
  X(texture_format_none, 3021, "TextureDesc.format is undefined")                                    \
  X(texture_too_large, 3022, "a TextureDesc extent exceeds the device limit")                        \
  X(texture_mip_levels, 3023, "TextureDesc.mip_levels is 0 or more than the full mip chain")        \
  X(texture_cube_shape, 3024, "a cube texture is not square or does not have 6 layers")             \
  X(texture_depth_format_usage, 3025, "a depth format is used for a 3-D texture or as a storage image") \
  X(texture_region, 3026, "a TextureRegion lies outside the texture or its mip level")             \
  X(data_size, 3027, "the data span's size does not match the region's size")                      \
  X(texture_layers, 3028, "a 2-D texture has depth_or_layers != 1 or an array has too many layers")  \
  X(texture_usage_none, 3029, "TextureDesc.usage has no flag set")                                   \
  X(sampler_lod_range, 3030, "SamplerDesc.min_lod > max_lod or a lod is not finite")                \
  X(sampler_anisotropy, 3031, "SamplerDesc.max_anisotropy is < 1, > 16 or not finite")               \
  X(shader_no_stage, 3040, "a ShaderDesc has neither a vertex nor a compute stage")                 \
  X(shader_mixed_stages, 3041, "a ShaderDesc mixes a compute stage with graphics stages")           \
  X(shader_kernel_without_compute, 3042, "a ShaderDesc carries a CPU kernel but no compute stage")  \
  X(shader_local_size, 3043, "a compute stage's local size is unknown, 0 or above the device limit") \
  X(shader_compile, 3044, "a shader stage failed to compile")                                        \
  X(shader_link, 3045, "a shader program failed to link")                                            \
  X(shader_no_kernel, 3046, "the null device dispatched a compute shader that has no CPU kernel")    \
  X(pipeline_shader_kind, 3050, "a graphics pipeline got a compute shader or vice versa")           \
  X(pipeline_vertex_layout, 3051, "a vertex attribute or buffer layout entry is invalid")           \
  X(pipeline_color_targets, 3052, "GraphicsPipelineDesc.color_targets exceeds the device limit")     \
  X(framebuffer_empty, 3060, "a FramebufferDesc has no attachment")                                  \
  X(framebuffer_attachment, 3061, "an attachment is not a render target, has the wrong aspect or mip/layer") \
  X(framebuffer_size_mismatch, 3062, "framebuffer attachments differ in size")                      \
  X(framebuffer_color_gap, 3063, "a colour attachment follows an empty one or exceeds the device limit") \
  X(cmd_pass_state, 3070, "a render pass was begun inside another, ended without begin, or left open") \
  X(cmd_outside_pass, 3071, "a draw was recorded outside a render pass")                            \
  X(cmd_inside_pass, 3072, "a dispatch, copy or update was recorded inside a render pass")          \
  X(cmd_no_pipeline, 3073, "a draw or dispatch has no pipeline of the right kind bound")           \
  X(cmd_binding_slot, 3074, "a binding slot is at or above the device limit")                      \
  X(cmd_buffer_usage, 3075, "a buffer is bound for a use its BufferDesc.usage does not include")    \
  X(cmd_texture_usage, 3076, "a texture is bound for a use its TextureDesc.usage does not include") \
  X(cmd_missing_binding, 3077, "a draw needs a vertex or index buffer that is not bound")          \
  X(cmd_dispatch_size, 3078, "a dispatch group count is 0 or above the device limit")              \
  X(cmd_debug_group, 3079, "a debug group was popped without a push or left open")                 \
  X(cmd_timer_state, 3080, "a timer was ended without begin, begun twice or left open")            \
  X(cmd_barrier_empty, 3081, "a barrier has no flag set")                                           \
  X(cmd_uniform_size, 3082, "pushed uniform data is empty or larger than the device limit")        \
  X(cmd_copy_mismatch, 3083, "a texture copy's source and destination differ in format or the regions do not fit") \
  X(cmd_framebuffer_mismatch, 3084, "the bound pipeline writes more colour targets than the framebuffer has, or sampling reads an attachment of the pass") \
  X(missing_barrier, 3085, "a command uses a resource a shader stored to, without a barrier covering that access in between") \
  X(gl_context, 3090, "no current OpenGL 4.5 core context or a needed extension is missing")       \
  X(gl_backend, 3091, "the OpenGL driver failed an operation")                                   \
  X(texture_import, 3092, "a host texture to import is not a texture of the kind, size or format its TextureDesc states")

namespace brume::rhi {

BRUME_ERROR_CATALOGUE(ErrorCode, rhi, BRUME_RHI_ERRORS);

// "stale_handle", ... ; "unknown" for a code outside the catalogue.
[[nodiscard]] std::string_view to_string(ErrorCode code);
[[nodiscard]] std::string_view description(ErrorCode code);

// Every code of the catalogue, in declaration order (tests check each one is produced).
[[nodiscard]] std::span<const ErrorCode> all_error_codes();

// The ErrorCode of an Error made by the RHI (reads Error::code).
[[nodiscard]] inline ErrorCode error_code(const Error& e) { return static_cast<ErrorCode>(e.code); }

template <class... Args>
[[nodiscard]] Error rhi_error(ErrorCode code, fmt::format_string<Args...> f, Args&&... args) {
  return Error{static_cast<int>(code),
               fmt::format("{} [rhi.{}]", fmt::format(f, std::forward<Args>(args)...), to_string(code))};
}

}  // namespace brume::rhi

// RHI plain data: handles, formats, enums, resource and pipeline descs, device capabilities.
//
// Every *Desc is plain data whose default values are valid or rejected with a named error (sizes of
// 0 must be set). Descs hold string_views and spans: the device copies what it keeps, so a desc may
// point into temporaries that live only for the create call.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "brume/base/handle.hpp"
#include "brume/rhi/cpu_kernel.hpp"
#include "brume/rhi/cpu_raster.hpp"

namespace brume::rhi {

// ---- handles (index + generation: a handle to a destroyed resource is detected, never aliased) ----
struct BufferTag {};
struct TextureTag {};
struct SamplerTag {};
struct ShaderTag {};
struct PipelineTag {};
struct FramebufferTag {};
struct TimerTag {};
using BufferHandle = Handle<BufferTag>;
using TextureHandle = Handle<TextureTag>;
using SamplerHandle = Handle<SamplerTag>;
using ShaderHandle = Handle<ShaderTag>;
using PipelineHandle = Handle<PipelineTag>;
using FramebufferHandle = Handle<FramebufferTag>;
using TimerHandle = Handle<TimerTag>;

inline constexpr std::uint32_t kMaxColorTargets = 8;
inline constexpr std::uint32_t kMaxVertexAttributes = 16;
inline constexpr std::uint32_t kMaxVertexBuffers = 8;

// ---- flags ----
template <class E>
struct EnableFlags : std::false_type {};
template <class E>
concept FlagEnum = EnableFlags<E>::value;
template <FlagEnum E>
constexpr E operator|(E a, E b) {
  return static_cast<E>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
template <FlagEnum E>
constexpr E operator&(E a, E b) {
  return static_cast<E>(static_cast<std::uint32_t>(a) & static_cast<std::uint32_t>(b));
}
template <FlagEnum E>
constexpr bool any(E a) {
  return static_cast<std::uint32_t>(a) != 0;
}
template <FlagEnum E>
constexpr bool has(E set, E flag) {
  return (static_cast<std::uint32_t>(set) & static_cast<std::uint32_t>(flag)) != 0;
}

// ---- buffers ----
enum class BufferUsage : std::uint32_t { none = 0, vertex = 1, index = 2, uniform = 4, storage = 8 };
template <>
struct EnableFlags<BufferUsage> : std::true_type {};

struct BufferDesc {
  std::string_view name{};
  std::uint64_t size = 0;  // bytes; must be > 0
  BufferUsage usage = BufferUsage::none;
  std::span<const std::byte> initial_data{};  // empty (zero-filled) or exactly `size` bytes
};

// Buffers are always updatable (Device::update_buffer, CommandList::update_buffer).
struct BufferInfo {
  std::string name{};
  std::uint64_t size = 0;
  BufferUsage usage = BufferUsage::none;
};

// ---- textures ----
enum class TextureType : std::uint8_t { tex2d, tex2d_array, tex3d, cube };
enum class TextureUsage : std::uint32_t { none = 0, sampled = 1, storage = 2, render_target = 4 };
template <>
struct EnableFlags<TextureUsage> : std::true_type {};

struct TextureDesc {
  std::string_view name{};
  TextureType type = TextureType::tex2d;
  Format format = Format::rgba8;
  std::uint32_t width = 0;   // must be set
  std::uint32_t height = 0;  // must be set
  std::uint32_t depth_or_layers = 1;  // 3-D: depth; 2-D array: layers; cube: 6; 2-D: 1
  std::uint32_t mip_levels = 1;
  TextureUsage usage = TextureUsage::sampled;
};

struct TextureInfo {
  std::string name{};
  TextureType type = TextureType::tex2d;
  Format format = Format::undefined;
  std::uint32_t width = 0, height = 0, depth_or_layers = 1, mip_levels = 1;
  TextureUsage usage = TextureUsage::none;
};

// A box of one mip level. z is the first depth slice (3-D), array layer (2-D array) or face (cube:
// +X -X +Y -Y +Z -Z). width/height/depth of 0 mean "the whole mip level from x/y/z on".
// Host data for a region is tightly packed, x fastest, then y, then z, texel_size(format) per texel.
struct TextureRegion {
  std::uint32_t mip = 0;
  std::uint32_t x = 0, y = 0, z = 0;
  std::uint32_t width = 0, height = 0, depth = 0;
};

// ---- samplers ----
enum class Filter : std::uint8_t { linear, nearest };
enum class MipFilter : std::uint8_t { none, nearest, linear };
enum class Wrap : std::uint8_t { clamp_to_edge, repeat, mirrored_repeat };
enum class CompareOp : std::uint8_t { less, less_equal, greater, greater_equal, equal, not_equal, always, never };

struct SamplerDesc {
  std::string_view name{};
  Filter min_filter = Filter::linear;
  Filter mag_filter = Filter::linear;
  MipFilter mip_filter = MipFilter::none;
  Wrap wrap_u = Wrap::clamp_to_edge, wrap_v = Wrap::clamp_to_edge, wrap_w = Wrap::clamp_to_edge;
  float min_lod = 0.0f;
  float max_lod = 1000.0f;
  float max_anisotropy = 1.0f;
  bool compare = false;  // depth comparison (shadow samplers)
  CompareOp compare_op = CompareOp::less_equal;
};

// ---- shaders ----
// One stage's GLSL as embedded by brume_add_shaders: `source` is <name>, `files` is <name>_files
// (source-string number -> file name), so compile errors name the file and line the author wrote.
struct StageSource {
  std::string_view source{};
  std::span<const std::string_view> files{};
  [[nodiscard]] bool empty() const { return source.empty(); }
};

struct ShaderDesc {
  std::string_view name{};
  StageSource vertex{};
  StageSource geometry{};
  StageSource fragment{};  // may be empty (depth-only passes)
  StageSource compute{};   // exclusive with the graphics stages
  // Compute: the work group size. {0,0,0} = read from the source's `layout(local_size_x = N, ...) in;`
  // (literal numbers only); the GL device checks it against the linked program.
  Uint3 local_size{0, 0, 0};
  // Compute only, optional: what the null device runs for each dispatch (see cpu_kernel.hpp).
  CpuKernel cpu_kernel{};
  // Graphics only, optional: the vertex/fragment twins the null device rasterises with (cpu_raster.hpp).
  CpuRasterStages cpu_raster{};
};

// ---- pipelines ----
enum class VertexFormat : std::uint8_t { none, float1, float2, float3, float4, uint1, uint2, uint3, uint4, unorm8x4 };
[[nodiscard]] std::uint32_t vertex_format_size(VertexFormat f);

// Attribute i of VertexLayout::attributes is shader input location i.
struct VertexAttribute {
  VertexFormat format = VertexFormat::none;  // none = location unused
  std::uint32_t buffer_slot = 0;
  std::uint32_t offset = 0;  // bytes within a vertex
};
struct VertexBufferLayout {
  std::uint32_t stride = 0;  // bytes; must be > 0 when an attribute uses the slot
  bool per_instance = false;
};
struct VertexLayout {
  std::array<VertexAttribute, kMaxVertexAttributes> attributes{};
  std::array<VertexBufferLayout, kMaxVertexBuffers> buffers{};
};

enum class Primitive : std::uint8_t { triangles, triangle_strip, lines, line_strip, points };
enum class CullMode : std::uint8_t { none, back, front };
enum class FrontFace : std::uint8_t { ccw, cw };
enum class PolygonMode : std::uint8_t { fill, line };  // line: wireframe debug views
// replace: dst = src. additive: dst = src + dst. alpha: dst = src*a + dst*(1-a) (alpha: a + dst.a*(1-a)).
enum class BlendMode : std::uint8_t { replace, additive, alpha };

struct RasterState {
  CullMode cull = CullMode::none;
  FrontFace front_face = FrontFace::ccw;
  PolygonMode polygon = PolygonMode::fill;
};
struct DepthState {
  bool test = false;
  bool write = false;
  CompareOp compare = CompareOp::less;
  bool clamp = false;  // depth clamp instead of near/far clipping (needs Capabilities::depth_clamp)
};

struct GraphicsPipelineDesc {
  std::string_view name{};
  ShaderHandle shader{};
  VertexLayout vertex_layout{};
  Primitive primitive = Primitive::triangles;
  RasterState raster{};
  DepthState depth{};
  std::uint32_t color_targets = 1;  // how many colour outputs the fragment shader writes
  std::array<BlendMode, kMaxColorTargets> blend{};
};

struct ComputePipelineDesc {
  std::string_view name{};
  ShaderHandle shader{};
};

// ---- framebuffers and passes ----
struct Attachment {
  TextureHandle texture{};  // invalid = unused
  std::uint32_t mip = 0;
  std::uint32_t layer = 0;  // array layer, cube face or 3-D slice (ignored when layered)
  bool layered = false;     // bind every layer (layered rendering through a geometry shader)
};
struct FramebufferDesc {
  std::string_view name{};
  std::array<Attachment, kMaxColorTargets> colors{};  // leading entries; no gaps
  Attachment depth{};
};

enum class LoadOp : std::uint8_t { load, clear, dont_care };
struct ColorLoad {
  LoadOp op = LoadOp::load;
  std::array<float, 4> clear{0.0f, 0.0f, 0.0f, 0.0f};  // r32ui targets clear to the values cast to uint
};
// width/height of 0 = the framebuffer's size (default framebuffer: the GL viewport currently set,
// so passes on the window should give the window's size explicitly).
struct Viewport {
  std::int32_t x = 0, y = 0;
  std::uint32_t width = 0, height = 0;
};
struct RenderPassDesc {
  FramebufferHandle framebuffer{};  // invalid = the window's default framebuffer (GL with a window only)
  std::array<ColorLoad, kMaxColorTargets> colors{};
  LoadOp depth_op = LoadOp::load;
  float clear_depth = 1.0f;
  Viewport viewport{};
};

// ---- commands' enums ----
enum class IndexType : std::uint8_t { uint16, uint32 };
// How a shader uses a storage image or storage buffer binding. Anything but read_only counts as a
// write that later accesses need a barrier for (the device cannot see which bytes a shader stores).
enum class StorageAccess : std::uint8_t { read_write, read_only, write_only };
using ImageAccess = StorageAccess;
// What later commands read that earlier commands wrote through storage buffers/images (GL memory barriers).
enum class BarrierFlags : std::uint32_t {
  none = 0,
  storage_buffer = 1,   // SSBO reads/writes
  image = 2,            // image load/store
  texture_fetch = 4,    // sampling a texture written as an image
  uniform = 8,          // uniform buffer reads of data written by shaders
  vertex_index = 16,    // vertex/index pulls of data written by shaders
  framebuffer = 32,     // rendering into what shaders wrote
  transfer = 64,        // copies, updates and readbacks
  all = 127,
};
template <>
struct EnableFlags<BarrierFlags> : std::true_type {};

// ---- capabilities (configurable on the null device, so fallbacks are testable) ----
struct Capabilities {
  bool compute = true;
  bool geometry_shaders = true;
  bool timer_queries = true;
  bool depth_clamp = true;
  bool polygon_mode_line = true;
  bool default_framebuffer = false;  // a window to present to
  std::uint32_t max_color_targets = kMaxColorTargets;
  std::uint32_t max_texture_size_2d = 16384;
  std::uint32_t max_texture_size_3d = 2048;
  std::uint32_t max_array_layers = 2048;
  std::uint32_t max_compute_invocations = 1024;  // per work group
  std::uint32_t max_compute_group_count = 65535; // per dimension
  std::uint32_t max_uniform_block_size = 65536;
  std::uint32_t uniform_offset_alignment = 256;  // bytes, for bind_uniform_buffer offsets
  std::uint32_t storage_offset_alignment = 256;  // bytes, for bind_storage_buffer offsets
  std::uint32_t max_uniform_bindings = 14;
  std::uint32_t max_storage_bindings = 16;
  std::uint32_t max_texture_bindings = 16;
  std::uint32_t max_image_bindings = 8;
};

}  // namespace brume::rhi

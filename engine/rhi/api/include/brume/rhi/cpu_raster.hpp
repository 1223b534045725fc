// CPU twins of a graphics shader's vertex and fragment stages, which the null device rasterises into the bound framebuffer.
//
// A graphics ShaderDesc may carry `cpu_raster = {.vertex = ..., .fragment = ...}` beside its GLSL,
// the way a compute ShaderDesc carries `cpu_kernel`. On the null device a draw whose pipeline's
// shader has CPU stages is rasterised: the vertex kernel runs once per vertex, triangles are
// clipped, culled and rasterised with GL's conventions (pixel centres at +0.5, window origin at the
// bottom left, depth in [0, 1], a top-left fill rule in those y-up window coordinates), the fragment
// kernel runs once per covered pixel that passes the depth test, and its colours are blended and
// converted into each colour target's format as KernelImage::store does. Draws whose shader has
// no CPU stages are only recorded.
//
// Kernels run on several threads at once (one screen tile per job) and must be pure: read the
// bindings, write only their output struct (never storage buffers or images). Then every frame is
// bit-identical for every thread count.
//
//   .cpu_raster = {
//       .vertex = [](const rhi::KernelBindings& b, const rhi::VertexInput& in, rhi::VertexOutput& out) {
//         const auto cam = b.uniform<CameraBlock>(BRUME_UBO_CAMERA);
//         const glm::vec4 p = cam.view_proj * glm::vec4(in.attributes[0][0], in.attributes[0][1], in.attributes[0][2], 1);
//         out.position = {p.x, p.y, p.z, p.w};
//         out.varyings[0] = in.attributes[1];
//       },
//       .fragment = [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
//         out.colors[0] = rhi::sample(b, 0, in.varyings[0][0], in.varyings[0][1]);  // cpu_sampling.hpp
//       },
//       .varyings = 1}
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "brume/rhi/cpu_kernel.hpp"

namespace brume::rhi {

using Float4 = std::array<float, 4>;

// What a CPU vertex kernel may output besides the position (GLSL `out vec4` locations 0..7).
inline constexpr std::uint32_t kMaxVaryings = 8;
// Vertex inputs and colour outputs the CPU stages see; equal to kMaxVertexAttributes and
// kMaxColorTargets of types.hpp (checked where both are visible).
inline constexpr std::uint32_t kCpuVertexInputs = 16;
inline constexpr std::uint32_t kCpuColorOutputs = 8;

struct VertexInput {
  std::uint32_t vertex_id = 0;    // gl_VertexID: first_vertex + i, or the index plus base_vertex
  std::uint32_t instance_id = 0;  // gl_InstanceID: 0 .. instance_count - 1 (first_instance not added)
  // Attribute at location i, decoded as GL feeds a vec4 input: missing components are (0, 0, 0, 1),
  // unorm8x4 is divided by 255, uint formats arrive as their value converted to float. Unused
  // locations are (0, 0, 0, 1).
  std::array<Float4, kCpuVertexInputs> attributes{};
};

struct VertexOutput {
  Float4 position{0.0f, 0.0f, 0.0f, 1.0f};  // gl_Position, clip space
  std::array<Float4, kMaxVaryings> varyings{};
};

struct FragmentInput {
  // gl_FragCoord: window x, y of the pixel centre (pixel (i, j) has x = i + 0.5, y = j + 0.5, rows
  // counted from the bottom), z = window depth in [0, 1], w = 1 / clip w.
  float x = 0.0f, y = 0.0f, z = 0.0f, w = 1.0f;
  bool front_facing = true;  // gl_FrontFacing
  // Perspective-correct interpolation of the vertex kernel's varyings (the first
  // CpuRasterStages::varyings of them; the rest are zero).
  std::array<Float4, kMaxVaryings> varyings{};
};

struct FragmentOutput {
  std::array<Float4, kCpuColorOutputs> colors{};  // layout(location = i) out; zero unless written
  bool discard = false;                           // GLSL `discard`: no colour and no depth write
};

using CpuVertexKernel = std::function<void(const KernelBindings& bindings, const VertexInput& in, VertexOutput& out)>;
using CpuFragmentKernel =
    std::function<void(const KernelBindings& bindings, const FragmentInput& in, FragmentOutput& out)>;

// The CPU stages of one graphics shader. Both empty: draws are recorded, not rasterised. A vertex
// kernel without a fragment kernel is allowed only for a shader without a GLSL fragment stage
// (depth-only passes); a fragment kernel always needs a vertex kernel (full-screen passes use
// fullscreen_vertex_kernel()).
struct CpuRasterStages {
  CpuVertexKernel vertex{};
  CpuFragmentKernel fragment{};
  std::uint32_t varyings = kMaxVaryings;  // how many of VertexOutput::varyings the fragment stage reads (0..8)

  [[nodiscard]] bool empty() const { return !vertex && !fragment; }
};

// The twin of engine/render/shaders/fullscreen.vert: for gl_VertexID 0, 1, 2 the triangle
// (-1,-1), (3,-1), (-1,3) at depth 0 and w 1, with varyings[0].xy = v_uv = (0,0), (2,0), (0,2)
// (zw = 0), so v_uv is (0,0) at the viewport's bottom-left corner and (1,1) at its top-right.
[[nodiscard]] CpuVertexKernel fullscreen_vertex_kernel();

}  // namespace brume::rhi

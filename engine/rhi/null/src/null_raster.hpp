// Rasterizer: the null device's deterministic CPU rasteriser for draws whose shader carries CPU stages (cpu_raster.hpp).
//
// One draw = the vertex kernel over every vertex (parallel over vertices), primitive assembly,
// clipping in clip space (near and far planes unless the pipeline clamps depth, w > 0, and a guard
// band of +-64 viewports so snapped coordinates fit 64-bit edge functions), culling, then a
// half-space rasteriser over 32x32-pixel screen tiles: each tile is one job and walks the draw's
// triangles in submission order, so every pixel sees the same operations in the same order for
// any thread count. Vertices snap to 1/256 pixel (llvmpipe's subpixel grid); coverage is exact
// integer arithmetic with a top-left fill rule in GL's y-up window coordinates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "brume/rhi/cpu_raster.hpp"
#include "brume/rhi/types.hpp"

namespace brume::jobs {
class JobSystem;
}

namespace brume::rhi::null_raster {

// One layer of one mip level of a render target.
struct Target {
  KernelImage image{};
  std::uint32_t layer = 0;
};

// What draws read and write besides the kernels' bindings: the open pass's targets and viewport,
// the bound vertex and index buffers. The device keeps one per command list.
struct DrawState {
  std::array<Target, kMaxColorTargets> colors{};
  std::uint32_t color_count = 0;
  Target depth{};
  std::uint32_t target_width = 0, target_height = 0;  // the framebuffer's size (0: no framebuffer)
  Viewport viewport{};
  std::array<std::span<const std::byte>, kMaxVertexBuffers> vertex_buffers{};  // from the bound offset on
  std::span<const std::byte> index_buffer{};                                  // from the bound offset on
  IndexType index_type = IndexType::uint32;
};

struct DrawCall {
  std::uint32_t count = 0;  // vertices, or indices when indexed
  std::uint32_t instance_count = 1;
  std::uint32_t first = 0;  // first vertex, or first index when indexed
  std::int32_t base_vertex = 0;
  std::uint32_t first_instance = 0;
  bool indexed = false;
};

class Rasterizer {
 public:
  explicit Rasterizer(jobs::JobSystem* jobs) : jobs_(jobs) {}

  // Rasterises the draw when `stages` has a vertex kernel and the pipeline fills triangles
  // (triangle lists and strips); lines, points and wireframe are left to the trace.
  void draw(const DrawState& state, const GraphicsPipelineDesc& pipeline, const CpuRasterStages& stages,
            const KernelBindings& bindings, const DrawCall& call);

  static constexpr std::int32_t kTileSize = 32;

  // A clipped, snapped and set-up triangle, counter-clockwise in window coordinates.
  struct Triangle {
    std::array<std::int64_t, 3> x{}, y{};  // window position in 1/256 pixel
    std::int64_t area2 = 0;                // twice the signed area, > 0
    std::array<float, 3> z{};              // window depth
    std::array<float, 3> inv_w{};          // 1 / clip w
    std::array<float, 3> wx{}, wy{};       // window position before snapping, pixels
    double inv_area = 0.0;                 // 1 / twice the unsnapped area (0: degenerate in float)
    std::int32_t min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // covered pixel box (inclusive), in the viewport
    std::uint32_t varyings = 0;            // first of 3 * varying count entries of triangle_varyings_
    bool front_facing = true;
  };

 private:
  jobs::JobSystem* jobs_;
  // Scratch reused across draws.
  std::vector<VertexOutput> vertices_;
  std::vector<std::uint32_t> primitive_vertices_;  // 3 per triangle, indices into vertices_
  std::vector<Triangle> triangles_;
  std::vector<Float4> triangle_varyings_;  // 3 * varyings per triangle
  std::vector<std::vector<std::uint32_t>> tile_triangles_;
};

}  // namespace brume::rhi::null_raster

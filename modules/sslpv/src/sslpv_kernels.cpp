// CPU twins of the SSLPV passes: the same float operations the GLSL does, in the same order.
#include "sslpv_kernels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_sampling.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sslpv_blocks.hpp"
#include "brume/sslpv/sslpv_texel_math.hpp"

namespace brume::sslpv {
namespace {

std::size_t padded_cells(glm::uvec4 d) { return std::size_t{d.x + 2} * (d.y + 2) * (d.z + 2); }
std::size_t padded_index(glm::uvec4 d, std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return (std::size_t{z + 1} * (d.y + 2) + (y + 1)) * (d.x + 2) + (x + 1);
}
glm::vec3 xyz(const rhi::Float4& v) { return {v[0], v[1], v[2]}; }

// The texel rectangle [lo, hi] of a face that can hold points of the box [b0, b1]: the bounding
// rectangle of the corners' projections, one texel wider on each side; the whole face when a
// corner lies behind the light. False when the box projects outside the face.
bool texel_rect(const glm::mat4& vp, glm::vec3 b0, glm::vec3 b1, int n, int lo[2], int hi[2]) {
  float mn[2] = {1e30f, 1e30f}, mx[2] = {-1e30f, -1e30f};
  for (int i = 0; i < 8; ++i) {
    const glm::vec4 c = vp * glm::vec4((i & 1) ? b1.x : b0.x, (i & 2) ? b1.y : b0.y, (i & 4) ? b1.z : b0.z, 1.0f);
    if (!(c.w > 1e-6f)) {
      lo[0] = lo[1] = 0;
      hi[0] = hi[1] = n - 1;
      return true;
    }
    for (int a = 0; a < 2; ++a) {
      const float v = (c[a] / c.w * 0.5f + 0.5f) * static_cast<float>(n);
      mn[a] = std::min(mn[a], v);
      mx[a] = std::max(mx[a], v);
    }
  }
  for (int a = 0; a < 2; ++a) {
    if (mx[a] < -1.0f || mn[a] > static_cast<float>(n) + 1.0f) return false;
    // Clamped before the conversion: a corner just in front of the light projects arbitrarily far.
    const float fn = static_cast<float>(n);
    lo[a] = std::max(0, static_cast<int>(std::floor(std::clamp(mn[a], -2.0f, fn + 2.0f))) - 1);
    hi[a] = std::min(n - 1, static_cast<int>(std::floor(std::clamp(mx[a], -2.0f, fn + 2.0f))) + 1);
  }
  return true;
}

}  // namespace

rhi::CpuRasterStages rsm_stages() {
  rhi::CpuRasterStages s;
  s.vertex = [](const rhi::KernelBindings& b, const rhi::VertexInput& in, rhi::VertexOutput& out) {
    const auto face = b.uniform<RsmFaceBlock>(BRUME_UBO_PASS);
    const auto draw = b.uniform<RsmDrawBlock>(BRUME_UBO_DRAW);
    const glm::vec4 w = draw.model * glm::vec4(in.attributes[0][0], in.attributes[0][1], in.attributes[0][2], 1.0f);
    const glm::vec4 p = face.view_proj * w;
    const glm::vec3 n = glm::mat3(draw.normal_matrix) * glm::vec3(in.attributes[1][0], in.attributes[1][1], in.attributes[1][2]);
    out.position = {p.x, p.y, p.z, p.w};
    out.varyings[0] = {w.x, w.y, w.z, 1.0f};
    out.varyings[1] = {n.x, n.y, n.z, 0.0f};
  };
  s.fragment = [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const auto face = b.uniform<RsmFaceBlock>(BRUME_UBO_PASS);
    const auto draw = b.uniform<RsmDrawBlock>(BRUME_UBO_DRAW);
    const glm::vec3 p = xyz(in.varyings[0]);
    const glm::vec3 n = glm::normalize(xyz(in.varyings[1]));
    const bool translucent = draw.params.x > 0.5f;
    const glm::vec3 flux = translucent ? rsm_texel_flux(face, in.x, in.y, p) : glm::vec3(0.0f);
    out.colors[0] = {p.x, p.y, p.z, translucent ? 1.0f : 0.0f};
    out.colors[1] = {n.x, n.y, n.z, draw.params.y};
    out.colors[2] = {flux.x, flux.y, flux.z, 0.0f};
  };
  s.varyings = 2;
  return s;
}

rhi::CpuKernel inject_kernel() {
  return [](const rhi::KernelContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const rhi::KernelBindings& b = ctx.bindings;
    const auto blk = b.uniform<InjectBlock>(BRUME_UBO_PASS);
    const auto grid = b.storage<float>(SSLPV_SSBO_GRIDS);
    const rhi::KernelImage& pos = b.texture(SSLPV_TEX_RSM_POSITION);
    const rhi::KernelImage& nor = b.texture(SSLPV_TEX_RSM_NORMAL);
    const rhi::KernelImage& flx = b.texture(SSLPV_TEX_RSM_FLUX);
    const glm::uvec4 d = blk.dims;
    const std::size_t cells = std::size_t{d.x} * d.y * d.z, pc = padded_cells(d);
    const glm::vec3 origin(blk.origin);
    const float cell = blk.origin.w;
    const int n = static_cast<int>(blk.rsm.x);
    for (std::size_t id = begin; id < std::min<std::size_t>(end, cells); ++id) {
      const auto x = static_cast<std::uint32_t>(id % d.x), y = static_cast<std::uint32_t>((id / d.x) % d.y),
                 z = static_cast<std::uint32_t>(id / (std::size_t{d.x} * d.y));
      const glm::vec3 b0 = origin + cell * glm::vec3(x, y, z);
      const glm::vec3 b1 = origin + cell * glm::vec3(x + 1, y + 1, z + 1);
      float c[12] = {};
      const bool lit = x >= blk.cell_lo.x && y >= blk.cell_lo.y && z >= blk.cell_lo.z && x < blk.cell_hi.x &&
                       y < blk.cell_hi.y && z < blk.cell_hi.z;
      for (std::uint32_t f = 0; lit && f < d.w; ++f) {
        int lo[2], hi[2];
        if (!texel_rect(blk.view_proj[f], b0, b1, n, lo, hi)) continue;
        const glm::vec4 light = blk.light[f];
        for (int ty = lo[1]; ty <= hi[1]; ++ty)
          for (int tx = lo[0]; tx <= hi[0]; ++tx) {
            const auto ux = static_cast<std::uint32_t>(tx), uy = static_cast<std::uint32_t>(ty);
            const rhi::Float4 p4 = pos.load(ux, uy, f);
            if (!(p4[3] > 0.5f)) continue;
            const glm::vec3 p = xyz(p4);
            const glm::vec3 g = (p - origin) / cell;
            if (!(g.x >= 0.0f && g.y >= 0.0f && g.z >= 0.0f && g.x < static_cast<float>(d.x) &&
                  g.y < static_cast<float>(d.y) && g.z < static_cast<float>(d.z)))
              continue;
            if (static_cast<std::uint32_t>(g.x) != x || static_cast<std::uint32_t>(g.y) != y ||
                static_cast<std::uint32_t>(g.z) != z)
              continue;
            const rhi::Float4 n4 = nor.load(ux, uy, f);
            const glm::vec3 w = static_cast<int>(light.w) == SSLPV_LIGHT_DIRECTIONAL
                                    ? glm::vec3(light)
                                    : glm::normalize(p - glm::vec3(light));
            std::array<float, 4> sh{};
            if (!texel_vpl_per_flux(w, xyz(n4), n4[3], sh)) continue;
            const rhi::Float4 phi = flx.load(ux, uy, f);
            for (int ch = 0; ch < 3; ++ch)
              for (int k = 0; k < 4; ++k) c[4 * ch + k] += phi[static_cast<std::size_t>(ch)] * sh[static_cast<std::size_t>(k)];
          }
      }
      const std::size_t i = padded_index(d, x, y, z);
      for (int a = 0; a < 12; ++a) {
        grid[(SSLPV_GRID_A + static_cast<std::size_t>(a)) * pc + i] = c[a];
        grid[(SSLPV_GRID_ACCUM + static_cast<std::size_t>(a)) * pc + i] = blk.rsm.y != 0 ? c[a] : 0.0f;
      }
    }
  };
}

rhi::CpuKernel propagate_kernel() {
  return [](const rhi::KernelContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const rhi::KernelBindings& b = ctx.bindings;
    const auto blk = b.uniform<PropagateBlock>(BRUME_UBO_PASS);
    const auto grid = b.storage<float>(SSLPV_SSBO_GRIDS);
    const GridDims d{blk.dims.x, blk.dims.y, blk.dims.z};
    const std::size_t cells = d.cells(), pc = padded_cells(blk.dims);
    if (begin >= cells) return;
    std::array<SideTransfer, 6> sides{};
    for (std::size_t s = 0; s < 6; ++s) {
      const glm::vec4 a = blk.sides[2 * s], c = blk.sides[2 * s + 1];
      sides[s] = {static_cast<int>(c.y), a.x, a.y, a.z, a.w, c.x};
    }
    float* base = grid.data();
    for (std::size_t ch = 0; ch < 3; ++ch) {
      GridArrays g{};
      for (std::size_t k = 0; k < 4; ++k) {
        g.src[k] = base + (blk.bases.x + 4 * ch + k) * pc;
        g.dst[k] = base + (blk.bases.y + 4 * ch + k) * pc;
        g.acc[k] = base + (blk.bases.z + 4 * ch + k) * pc;
      }
      g.f0 = base + (blk.bases.w + ch) * pc;
      g.f1 = base + (blk.bases.w + 3 + ch) * pc;
      propagate_cells(g, d, sides, begin, std::min<std::size_t>(end, cells), blk.dims.w != 0);
    }
  };
}

rhi::CpuKernel resolve_kernel() {
  return [](const rhi::KernelContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const rhi::KernelBindings& b = ctx.bindings;
    const auto blk = b.uniform<ResolveBlock>(BRUME_UBO_PASS);
    const auto grid = b.storage<float>(SSLPV_SSBO_GRIDS);
    const glm::uvec4 d = blk.dims;
    const std::size_t cells = std::size_t{d.x} * d.y * d.z, pc = padded_cells(d);
    for (std::size_t id = begin; id < std::min<std::size_t>(end, cells); ++id) {
      const auto x = static_cast<std::uint32_t>(id % d.x), y = static_cast<std::uint32_t>((id / d.x) % d.y),
                 z = static_cast<std::uint32_t>(id / (std::size_t{d.x} * d.y));
      const std::size_t i = padded_index(d, x, y, z);
      for (std::uint32_t ch = 0; ch < 3; ++ch) {
        rhi::Float4 v{};
        for (std::size_t k = 0; k < 4; ++k) v[k] = grid[(SSLPV_GRID_ACCUM + 4 * ch + k) * pc + i];
        if (d.w != 0) {
          const float f0 = grid[(SSLPV_GRID_MEDIUM + ch) * pc + i], f1 = grid[(SSLPV_GRID_MEDIUM + 3 + ch) * pc + i];
          v[0] = blk.scale.x * (f0 * v[0]);
          for (std::size_t k = 1; k < 4; ++k) v[k] = blk.scale.y * (f1 * v[k]);
        }
        b.image(SSLPV_IMG_ACCUM_FIRST + ch).store(x, y, z, v);
      }
    }
  };
}

rhi::CpuFragmentKernel render_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    out.colors[0] = {0.0f, 0.0f, 0.0f, 0.0f};
    const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const auto blk = b.uniform<RenderBlock>(BRUME_UBO_PASS);
    const float u = in.varyings[0][0], v = in.varyings[0][1];
    const rhi::Float4 n4 = rhi::sample(b, BRUME_TEX_GBUFFER_NORMAL, u, v);
    const bool debug = blk.dims.w > 0.5f;
    const int material = render::translucent_index_of(n4[3]);
    if (!(debug ? render::is_surface(n4[3]) : material >= 0)) return;
    const float depth = rhi::sample(b, BRUME_TEX_GBUFFER_DEPTH, u, v)[0];
    const glm::vec4 w = camera.inv_view_proj * glm::vec4(u * 2.0f - 1.0f, v * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
    const glm::vec3 p = glm::vec3(w) / w.w;
    const glm::vec3 n = glm::normalize(xyz(n4));
    const glm::vec3 origin(blk.origin);
    const float cell = blk.origin.w;
    const glm::vec3 dims(blk.dims);
    const glm::vec3 gp = (p - origin) / cell;
    // Ownership: only surface points inside the grid are this module's.
    if (!(gp.x >= 0.0f && gp.y >= 0.0f && gp.z >= 0.0f && gp.x <= dims.x && gp.y <= dims.y && gp.z <= dims.z)) return;
    // Half a cell inside the surface: the cell holding the surface point is often mostly outside it.
    const glm::vec3 uvw = (gp - 0.5f * n) / dims;
    const glm::vec3 eye(camera.camera_pos);
    const float cos_v = std::clamp(glm::dot(n, glm::normalize(eye - p)), 0.0f, 1.0f);
    float eta = 1.5f;
    if (material >= 0 && material < SSLPV_MAX_ETAS)
      eta = blk.eta[static_cast<std::size_t>(material / 4)][material % 4];
    const float t = debug ? 1.0f : fresnel_transmittance_f(cos_v, eta);
    const float inv_area = 1.0f / (cell * cell);
    for (std::uint32_t ch = 0; ch < 3; ++ch) {
      const rhi::Float4 s = rhi::sample_3d(b, BRUME_TEX_MODULE_FIRST + ch, uvw.x, uvw.y, uvw.z);
      const std::array<float, 4> c{s[0], s[1], s[2], s[3]};
      out.colors[0][ch] = std::max(0.0f, t * exit_factor_f(c, n) * inv_area);
    }
  };
}

}  // namespace brume::sslpv

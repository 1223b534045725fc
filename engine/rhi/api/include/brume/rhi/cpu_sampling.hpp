// Texture sampling for CPU kernels: GLSL texelFetch and texture() over a KernelImage, with GL's texel-centre conventions.
//
// Coordinates are normalised like GLSL's: texel i of a row of W spans u in [i/W, (i+1)/W) and its
// centre is at (i + 0.5)/W. Nearest picks texel floor(u*W); linear blends the two texels around
// u*W - 0.5 with weight frac(u*W - 0.5), per axis (bilinear in 2-D, trilinear in 3-D), each index
// wrapped by the sampler's Wrap mode. Textures bind mip 0 only and kernels have no derivatives, so
// filtering is the sampler's mag_filter (what GL uses at a 1:1 pixel-to-texel ratio). Comparison
// (shadow) samplers follow GL 4.5 8.23.1, see sample_compare(). Values are converted as KernelImage::load does.
//
// GL leaves the precision of filtering weights to the implementation (llvmpipe blends rgba8 with
// 8-bit weights), so linear filtering of unorm textures may differ from GL by about 1/255; nearest
// and texelFetch return the stored texel exactly.
#pragma once

#include <cstdint>

#include "brume/rhi/cpu_raster.hpp"
#include "brume/rhi/types.hpp"

namespace brume::rhi {

// GLSL texelFetch(t, ivec3(x, y, z), 0); z is the layer (array, cube face) or slice (3-D).
// Outside the image: (0, 0, 0, 0), what GL's robust access returns.
[[nodiscard]] Float4 texel_fetch(const KernelImage& image, std::int32_t x, std::int32_t y, std::int32_t z = 0);

// The texel index that `wrap` maps index i of an axis with `size` texels to.
[[nodiscard]] std::int32_t wrap_index(std::int32_t i, std::int32_t size, Wrap wrap);

// 2-D sampling of layer `layer` (0 for plain 2-D textures).
[[nodiscard]] Float4 sample_nearest(const KernelImage& image, float u, float v, Wrap wrap_u = Wrap::clamp_to_edge,
                                    Wrap wrap_v = Wrap::clamp_to_edge, std::uint32_t layer = 0);
[[nodiscard]] Float4 sample_bilinear(const KernelImage& image, float u, float v, Wrap wrap_u = Wrap::clamp_to_edge,
                                     Wrap wrap_v = Wrap::clamp_to_edge, std::uint32_t layer = 0);

// 3-D sampling (w selects the slice the way u and v select columns and rows).
[[nodiscard]] Float4 sample_nearest_3d(const KernelImage& image, float u, float v, float w,
                                       Wrap wrap_u = Wrap::clamp_to_edge, Wrap wrap_v = Wrap::clamp_to_edge,
                                       Wrap wrap_w = Wrap::clamp_to_edge);
[[nodiscard]] Float4 sample_trilinear(const KernelImage& image, float u, float v, float w,
                                      Wrap wrap_u = Wrap::clamp_to_edge, Wrap wrap_v = Wrap::clamp_to_edge,
                                      Wrap wrap_w = Wrap::clamp_to_edge);

// With a sampler's mag_filter and wrap modes.
[[nodiscard]] Float4 sample(const KernelImage& image, const SamplerDesc& sampler, float u, float v,
                            std::uint32_t layer = 0);
[[nodiscard]] Float4 sample_3d(const KernelImage& image, const SamplerDesc& sampler, float u, float v, float w);

// Depth comparison (GLSL sampler2DShadow / sampler2DArrayShadow, GL 4.5 8.23.1): each texel's
// stored depth D_t is compared with the reference r as `r <op> D_t` (compare_op less_equal: 1 where
// r <= D_t, i.e. lit), giving 0 or 1; nearest returns that of the texel floor(u*W), floor(v*H);
// linear blends the four results around (u*W - 0.5, v*H - 0.5) with the bilinear weights of
// sample_bilinear (the 2x2 PCF GL does; llvmpipe weighs exactly so). For a fixed-point depth
// format (depth24) r is clamped to [0, 1] first; depth32f compares r unclamped. `layer` is the
// array layer, already rounded (GL: clamp(round(w), 0, layers - 1)). The image must be a depth format.
[[nodiscard]] float sample_compare(const KernelImage& image, const SamplerDesc& sampler, float u, float v,
                                   std::uint32_t layer, float reference);
// texture(s, vec4(u, v, layer, reference)) for the depth texture and comparison sampler bound at `slot`.
[[nodiscard]] float sample_compare(const KernelBindings& bindings, std::uint32_t slot, float u, float v,
                                   std::uint32_t layer, float reference);

// GLSL texture(t, vec2(u, v)) / texture(t, vec3(u, v, w)) for the texture and sampler bound at `slot`.
[[nodiscard]] Float4 sample(const KernelBindings& bindings, std::uint32_t slot, float u, float v);
[[nodiscard]] Float4 sample_3d(const KernelBindings& bindings, std::uint32_t slot, float u, float v, float w);

}  // namespace brume::rhi

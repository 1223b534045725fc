// GL-convention texture sampling for CPU kernels (nearest, bilinear, trilinear, every Wrap mode).
#include "brume/rhi/cpu_sampling.hpp"

#include <cmath>

namespace brume::rhi {

namespace {

// Unwrapped index of the texel containing coordinate u (normalised) on an axis of `size` texels.
std::int32_t nearest_index(float u, std::int32_t size) {
  const float t = std::floor(u * static_cast<float>(size));
  // Far outside the image every wrap mode is periodic or clamped; keep the float->int conversion defined.
  const float limit = 1.0e9f;
  return static_cast<std::int32_t>(std::fmin(std::fmax(t, -limit), limit));
}

// The two texels around u and the weight of the second (GL's linear filter: centres at i + 0.5).
struct LinearTaps {
  std::int32_t i0;
  float a;
};
LinearTaps linear_taps(float u, std::int32_t size) {
  const float t = u * static_cast<float>(size) - 0.5f;
  const float f = std::floor(t);
  const float limit = 1.0e9f;
  return {static_cast<std::int32_t>(std::fmin(std::fmax(f, -limit), limit)), t - f};
}

Float4 lerp(const Float4& a, const Float4& b, float w) {
  Float4 r{};
  for (std::size_t c = 0; c < 4; ++c) r[c] = a[c] + (b[c] - a[c]) * w;
  return r;
}

std::int32_t extent(std::uint32_t e) { return static_cast<std::int32_t>(e); }

std::uint32_t layer_of(const KernelImage& image, std::uint32_t layer) {
  return layer < image.depth ? layer : image.depth - 1;
}

Float4 load(const KernelImage& image, std::int32_t x, std::int32_t y, std::uint32_t z) {
  return image.load(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), z);
}

}  // namespace

std::int32_t wrap_index(std::int32_t i, std::int32_t size, Wrap wrap) {
  switch (wrap) {
    case Wrap::clamp_to_edge: return i < 0 ? 0 : (i >= size ? size - 1 : i);
    case Wrap::repeat: {
      const std::int32_t m = i % size;
      return m < 0 ? m + size : m;
    }
    case Wrap::mirrored_repeat: {
      // GL 4.5 (8.14.2): (size - 1) - mirror((i mod 2*size) - size), mirror(a) = a >= 0 ? a : -(1 + a).
      const std::int32_t period = 2 * size;
      std::int32_t m = i % period;
      if (m < 0) m += period;
      const std::int32_t a = m - size;
      return (size - 1) - (a >= 0 ? a : -(1 + a));
    }
  }
  return 0;
}

Float4 texel_fetch(const KernelImage& image, std::int32_t x, std::int32_t y, std::int32_t z) {
  if (x < 0 || y < 0 || z < 0 || x >= extent(image.width) || y >= extent(image.height) || z >= extent(image.depth))
    return {0.0f, 0.0f, 0.0f, 0.0f};
  return load(image, x, y, static_cast<std::uint32_t>(z));
}

Float4 sample_nearest(const KernelImage& image, float u, float v, Wrap wrap_u, Wrap wrap_v, std::uint32_t layer) {
  BRUME_ASSERT(image.bound(), "sample_nearest: image not bound");
  const std::int32_t w = extent(image.width), h = extent(image.height);
  return load(image, wrap_index(nearest_index(u, w), w, wrap_u), wrap_index(nearest_index(v, h), h, wrap_v),
              layer_of(image, layer));
}

Float4 sample_bilinear(const KernelImage& image, float u, float v, Wrap wrap_u, Wrap wrap_v, std::uint32_t layer) {
  BRUME_ASSERT(image.bound(), "sample_bilinear: image not bound");
  const std::int32_t w = extent(image.width), h = extent(image.height);
  const LinearTaps tu = linear_taps(u, w), tv = linear_taps(v, h);
  const std::int32_t x0 = wrap_index(tu.i0, w, wrap_u), x1 = wrap_index(tu.i0 + 1, w, wrap_u);
  const std::int32_t y0 = wrap_index(tv.i0, h, wrap_v), y1 = wrap_index(tv.i0 + 1, h, wrap_v);
  const std::uint32_t z = layer_of(image, layer);
  const Float4 bottom = lerp(load(image, x0, y0, z), load(image, x1, y0, z), tu.a);
  const Float4 top = lerp(load(image, x0, y1, z), load(image, x1, y1, z), tu.a);
  return lerp(bottom, top, tv.a);
}

Float4 sample_nearest_3d(const KernelImage& image, float u, float v, float w, Wrap wrap_u, Wrap wrap_v, Wrap wrap_w) {
  BRUME_ASSERT(image.bound(), "sample_nearest_3d: image not bound");
  const std::int32_t sx = extent(image.width), sy = extent(image.height), sz = extent(image.depth);
  return load(image, wrap_index(nearest_index(u, sx), sx, wrap_u), wrap_index(nearest_index(v, sy), sy, wrap_v),
              static_cast<std::uint32_t>(wrap_index(nearest_index(w, sz), sz, wrap_w)));
}

Float4 sample_trilinear(const KernelImage& image, float u, float v, float w, Wrap wrap_u, Wrap wrap_v, Wrap wrap_w) {
  BRUME_ASSERT(image.bound(), "sample_trilinear: image not bound");
  const std::int32_t sx = extent(image.width), sy = extent(image.height), sz = extent(image.depth);
  const LinearTaps tu = linear_taps(u, sx), tv = linear_taps(v, sy), tw = linear_taps(w, sz);
  const std::int32_t x0 = wrap_index(tu.i0, sx, wrap_u), x1 = wrap_index(tu.i0 + 1, sx, wrap_u);
  const std::int32_t y0 = wrap_index(tv.i0, sy, wrap_v), y1 = wrap_index(tv.i0 + 1, sy, wrap_v);
  const auto z0 = static_cast<std::uint32_t>(wrap_index(tw.i0, sz, wrap_w));
  const auto z1 = static_cast<std::uint32_t>(wrap_index(tw.i0 + 1, sz, wrap_w));
  const auto plane = [&](std::uint32_t z) {
    return lerp(lerp(load(image, x0, y0, z), load(image, x1, y0, z), tu.a),
                lerp(load(image, x0, y1, z), load(image, x1, y1, z), tu.a), tv.a);
  };
  return lerp(plane(z0), plane(z1), tw.a);
}

Float4 sample(const KernelImage& image, const SamplerDesc& sampler, float u, float v, std::uint32_t layer) {
  return sampler.mag_filter == Filter::nearest ? sample_nearest(image, u, v, sampler.wrap_u, sampler.wrap_v, layer)
                                               : sample_bilinear(image, u, v, sampler.wrap_u, sampler.wrap_v, layer);
}

Float4 sample_3d(const KernelImage& image, const SamplerDesc& sampler, float u, float v, float w) {
  return sampler.mag_filter == Filter::nearest
             ? sample_nearest_3d(image, u, v, w, sampler.wrap_u, sampler.wrap_v, sampler.wrap_w)
             : sample_trilinear(image, u, v, w, sampler.wrap_u, sampler.wrap_v, sampler.wrap_w);
}

namespace {

bool compare_passes(CompareOp op, float r, float d) {
  switch (op) {
    case CompareOp::less: return r < d;
    case CompareOp::less_equal: return r <= d;
    case CompareOp::greater: return r > d;
    case CompareOp::greater_equal: return r >= d;
    case CompareOp::equal: return r == d;
    case CompareOp::not_equal: return r != d;
    case CompareOp::always: return true;
    case CompareOp::never: return false;
  }
  return false;
}

float compare_texel(const KernelImage& image, CompareOp op, std::int32_t x, std::int32_t y, std::uint32_t z, float r) {
  const float d = image.read<float>(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), z);
  return compare_passes(op, r, d) ? 1.0f : 0.0f;
}

}  // namespace

float sample_compare(const KernelImage& image, const SamplerDesc& sampler, float u, float v, std::uint32_t layer,
                     float reference) {
  BRUME_ASSERT(image.bound() && is_depth(image.format), "sample_compare: no depth image bound");
  const float r = image.format == Format::depth24 ? std::fmin(std::fmax(reference, 0.0f), 1.0f) : reference;
  const std::int32_t w = extent(image.width), h = extent(image.height);
  const std::uint32_t z = layer_of(image, layer);
  const CompareOp op = sampler.compare_op;
  if (sampler.mag_filter == Filter::nearest)
    return compare_texel(image, op, wrap_index(nearest_index(u, w), w, sampler.wrap_u),
                         wrap_index(nearest_index(v, h), h, sampler.wrap_v), z, r);
  const LinearTaps tu = linear_taps(u, w), tv = linear_taps(v, h);
  const std::int32_t x0 = wrap_index(tu.i0, w, sampler.wrap_u), x1 = wrap_index(tu.i0 + 1, w, sampler.wrap_u);
  const std::int32_t y0 = wrap_index(tv.i0, h, sampler.wrap_v), y1 = wrap_index(tv.i0 + 1, h, sampler.wrap_v);
  const float c00 = compare_texel(image, op, x0, y0, z, r), c10 = compare_texel(image, op, x1, y0, z, r);
  const float c01 = compare_texel(image, op, x0, y1, z, r), c11 = compare_texel(image, op, x1, y1, z, r);
  const float bottom = c00 + (c10 - c00) * tu.a;
  const float top = c01 + (c11 - c01) * tu.a;
  return bottom + (top - bottom) * tv.a;
}

float sample_compare(const KernelBindings& bindings, std::uint32_t slot, float u, float v, std::uint32_t layer,
                     float reference) {
  BRUME_ASSERT(slot < bindings.samplers.size() && bindings.samplers[slot] != nullptr, "kernel: no sampler bound");
  BRUME_ASSERT(bindings.samplers[slot]->compare, "sample_compare: the sampler bound is not a comparison sampler");
  return sample_compare(bindings.texture(slot), *bindings.samplers[slot], u, v, layer, reference);
}

Float4 sample(const KernelBindings& bindings, std::uint32_t slot, float u, float v) {
  BRUME_ASSERT(slot < bindings.samplers.size() && bindings.samplers[slot] != nullptr, "kernel: no sampler bound");
  return sample(bindings.texture(slot), *bindings.samplers[slot], u, v);
}

Float4 sample_3d(const KernelBindings& bindings, std::uint32_t slot, float u, float v, float w) {
  BRUME_ASSERT(slot < bindings.samplers.size() && bindings.samplers[slot] != nullptr, "kernel: no sampler bound");
  return sample_3d(bindings.texture(slot), *bindings.samplers[slot], u, v, w);
}

}  // namespace brume::rhi

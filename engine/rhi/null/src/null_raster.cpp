// Rasterizer: vertex fetch, clipping, triangle set-up, tiled half-space rasterisation, depth test and blending.
#include "null_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "brume/jobs/job_system.hpp"

namespace brume::rhi::null_raster {

static_assert(kCpuVertexInputs == kMaxVertexAttributes, "cpu_raster.hpp's vertex inputs must match the RHI's");
static_assert(kCpuColorOutputs == kMaxColorTargets, "cpu_raster.hpp's colour outputs must match the RHI's");

namespace {

constexpr std::int64_t kSubpixel = 256;      // 8 bits of subpixel precision
constexpr std::int64_t kHalfPixel = kSubpixel / 2;
// Clip-space |x|, |y| <= 64 w: window coordinates stay below 2^20 pixels for any viewport up to
// 16384, so snapped coordinates (2^28) give edge-function products below 2^57.
constexpr float kGuardBand = 64.0f;
constexpr float kMinW = 1.0e-6f;

// ---- vertex fetch ----
Float4 decode_attribute(VertexFormat f, std::span<const std::byte> buffer, std::uint64_t offset) {
  Float4 v{0.0f, 0.0f, 0.0f, 1.0f};
  const std::uint32_t size = vertex_format_size(f);
  if (f == VertexFormat::none || offset + size > buffer.size()) return v;  // robust access: nothing to read
  const std::byte* p = buffer.data() + offset;
  switch (f) {
    case VertexFormat::float1: case VertexFormat::float2: case VertexFormat::float3: case VertexFormat::float4:
      std::memcpy(v.data(), p, size);
      break;
    case VertexFormat::uint1: case VertexFormat::uint2: case VertexFormat::uint3: case VertexFormat::uint4:
      for (std::uint32_t c = 0; c < size / 4; ++c) {
        std::uint32_t u;
        std::memcpy(&u, p + 4 * c, 4);
        v[c] = static_cast<float>(u);
      }
      break;
    case VertexFormat::unorm8x4:
      for (std::size_t c = 0; c < 4; ++c) v[c] = static_cast<float>(std::to_integer<std::uint8_t>(p[c])) / 255.0f;
      break;
    case VertexFormat::none: break;
  }
  return v;
}

VertexInput fetch_vertex(const DrawState& st, const VertexLayout& layout, std::uint32_t vertex_id,
                         std::uint32_t instance_id, std::uint32_t first_instance) {
  VertexInput in;
  in.vertex_id = vertex_id;
  in.instance_id = instance_id;
  for (auto& a : in.attributes) a = {0.0f, 0.0f, 0.0f, 1.0f};
  for (std::uint32_t i = 0; i < kMaxVertexAttributes; ++i) {
    const VertexAttribute& a = layout.attributes[i];
    if (a.format == VertexFormat::none) continue;
    const VertexBufferLayout& bl = layout.buffers[a.buffer_slot];
    const std::uint64_t element = bl.per_instance ? std::uint64_t{first_instance} + instance_id : vertex_id;
    in.attributes[i] = decode_attribute(a.format, st.vertex_buffers[a.buffer_slot], element * bl.stride + a.offset);
  }
  return in;
}

std::uint32_t read_index(const DrawState& st, std::uint64_t i) {
  if (st.index_type == IndexType::uint16) {
    std::uint16_t v;
    std::memcpy(&v, st.index_buffer.data() + 2 * i, 2);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, st.index_buffer.data() + 4 * i, 4);
  return v;
}

// ---- clipping (homogeneous clip space) ----
struct ClipVertex {
  Float4 position;
  std::array<Float4, kMaxVaryings> varyings;
};
constexpr std::size_t kMaxClipVertices = 3 + 8;  // a triangle gains at most one vertex per plane

struct Plane {
  float x, y, z, w, offset;  // inside: x*px + y*py + z*pz + w*pw - offset >= 0
};

float distance(const Plane& p, const Float4& v) { return p.x * v[0] + p.y * v[1] + p.z * v[2] + p.w * v[3] - p.offset; }

// The clip planes a pipeline uses: near/far unless depth is clamped, w > 0, and the guard band.
std::uint32_t clip_planes(bool depth_clamp, std::array<Plane, 8>& planes) {
  std::uint32_t n = 0;
  if (!depth_clamp) {
    planes[n++] = {0, 0, 1, 1, 0};   // z >= -w
    planes[n++] = {0, 0, -1, 1, 0};  // z <= w
  }
  planes[n++] = {0, 0, 0, 1, kMinW};
  planes[n++] = {-1, 0, 0, kGuardBand, 0};
  planes[n++] = {1, 0, 0, kGuardBand, 0};
  planes[n++] = {0, -1, 0, kGuardBand, 0};
  planes[n++] = {0, 1, 0, kGuardBand, 0};
  return n;
}

ClipVertex lerp_vertex(const ClipVertex& a, const ClipVertex& b, float t, std::uint32_t varyings) {
  ClipVertex r{};
  for (std::size_t c = 0; c < 4; ++c) r.position[c] = a.position[c] + t * (b.position[c] - a.position[c]);
  for (std::uint32_t k = 0; k < varyings; ++k)
    for (std::size_t c = 0; c < 4; ++c) r.varyings[k][c] = a.varyings[k][c] + t * (b.varyings[k][c] - a.varyings[k][c]);
  return r;
}

// Sutherland-Hodgman against each plane in turn; returns the polygon's vertex count (0: culled).
std::size_t clip_polygon(std::array<ClipVertex, kMaxClipVertices>& poly, std::size_t n,
                         std::span<const Plane> planes, std::uint32_t varyings) {
  std::array<ClipVertex, kMaxClipVertices> out{};
  for (const Plane& pl : planes) {
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const ClipVertex& a = poly[i];
      const ClipVertex& b = poly[(i + 1) % n];
      const float da = distance(pl, a.position), db = distance(pl, b.position);
      if (da >= 0.0f) out[m++] = a;
      if ((da >= 0.0f) != (db >= 0.0f)) out[m++] = lerp_vertex(a, b, da / (da - db), varyings);
    }
    n = m;
    if (n < 3) return 0;
    std::copy_n(out.begin(), n, poly.begin());
  }
  return n;
}

// ---- fixed-point helpers ----
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

bool depth_passes(CompareOp op, float z, float stored) {
  switch (op) {
    case CompareOp::less: return z < stored;
    case CompareOp::less_equal: return z <= stored;
    case CompareOp::greater: return z > stored;
    case CompareOp::greater_equal: return z >= stored;
    case CompareOp::equal: return z == stored;
    case CompareOp::not_equal: return z != stored;
    case CompareOp::always: return true;
    case CompareOp::never: return false;
  }
  return false;
}

// The value a depth target holds for window depth z: depth24 stores z in 24-bit fixed point.
float depth_value(Format f, float z) {
  const float clamped = std::fmin(std::fmax(z, 0.0f), 1.0f);
  if (f != Format::depth24) return clamped;
  constexpr double kMax = 16777215.0;
  return static_cast<float>(std::nearbyint(static_cast<double>(clamped) * kMax) / kMax);
}

bool is_unorm(Format f) { return f == Format::r8 || f == Format::rg8 || f == Format::rgba8; }

void write_color(const Target& t, BlendMode mode, std::uint32_t x, std::uint32_t y, Float4 src) {
  const Format f = t.image.format;
  if (mode == BlendMode::replace || is_integer(f)) {  // GL never blends integer targets
    t.image.store(x, y, t.layer, src);
    return;
  }
  if (is_unorm(f))  // fixed-point targets clamp the source before blending
    for (float& c : src) c = std::fmin(std::fmax(c, 0.0f), 1.0f);
  const Float4 dst = t.image.load(x, y, t.layer);
  Float4 r{};
  if (mode == BlendMode::additive) {
    for (std::size_t c = 0; c < 4; ++c) r[c] = src[c] + dst[c];
  } else {
    const float a = src[3];
    for (std::size_t c = 0; c < 3; ++c) r[c] = src[c] * a + dst[c] * (1.0f - a);
    r[3] = a + dst[3] * (1.0f - a);
  }
  t.image.store(x, y, t.layer, r);
}

}  // namespace

void Rasterizer::draw(const DrawState& st, const GraphicsPipelineDesc& pipeline, const CpuRasterStages& stages,
                      const KernelBindings& bindings, const DrawCall& call) {
  if (!stages.vertex || pipeline.raster.polygon != PolygonMode::fill) return;
  if (pipeline.primitive != Primitive::triangles && pipeline.primitive != Primitive::triangle_strip) return;
  if (st.target_width == 0 || st.viewport.width == 0 || st.viewport.height == 0) return;
  if (call.count < 3 || call.instance_count == 0) return;

  // Pixels a fragment may land on: the viewport inside the framebuffer.
  const std::int32_t clip_x0 = std::max(0, st.viewport.x);
  const std::int32_t clip_y0 = std::max(0, st.viewport.y);
  const std::int32_t clip_x1 =
      static_cast<std::int32_t>(std::min<std::int64_t>(st.target_width, std::int64_t{st.viewport.x} + st.viewport.width)) - 1;
  const std::int32_t clip_y1 =
      static_cast<std::int32_t>(std::min<std::int64_t>(st.target_height, std::int64_t{st.viewport.y} + st.viewport.height)) - 1;
  if (clip_x1 < clip_x0 || clip_y1 < clip_y0) return;

  // ---- which vertices the draw's positions name ----
  std::uint32_t count = call.count;
  std::vector<std::uint32_t> indices;
  if (call.indexed) {
    const std::uint64_t isize = st.index_type == IndexType::uint16 ? 2 : 4;
    const std::uint64_t available = st.index_buffer.size() / isize;
    // Indices past the end of the buffer: GL's robust access may return anything; draw what exists.
    count = static_cast<std::uint32_t>(std::min<std::uint64_t>(count, available > call.first ? available - call.first : 0));
    indices.resize(count);
    for (std::uint32_t i = 0; i < count; ++i) indices[i] = read_index(st, std::uint64_t{call.first} + i);
  }
  if (count < 3) return;

  // Vertex shading is per unique vertex when the indices cover a dense range, else per position.
  std::uint32_t lo = 0, span = count;
  bool by_index = false;
  if (call.indexed) {
    const auto [mn, mx] = std::minmax_element(indices.begin(), indices.end());
    if (std::uint64_t{*mx} - *mn + 1 <= 2ull * count + 1024) {
      lo = *mn;
      span = *mx - *mn + 1;
      by_index = true;
    }
  }
  const auto vertex_id_of = [&](std::uint32_t slot_in_instance) -> std::uint32_t {
    if (!call.indexed) return call.first + slot_in_instance;
    const std::uint32_t index = by_index ? lo + slot_in_instance : indices[slot_in_instance];
    return static_cast<std::uint32_t>(static_cast<std::int64_t>(index) + call.base_vertex);
  };
  const std::uint32_t total = span * call.instance_count;
  vertices_.assign(total, VertexOutput{});
  const auto shade = [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t s = b; s < e; ++s) {
      const std::uint32_t inst = s / span;
      const VertexInput in = fetch_vertex(st, pipeline.vertex_layout, vertex_id_of(s % span), inst, call.first_instance);
      stages.vertex(bindings, in, vertices_[s]);
    }
  };
  if (jobs_ != nullptr)
    jobs_->parallel_for(total, 64, shade);
  else
    shade(0, total);

  // ---- primitive assembly (instance-major, GL's strip winding) ----
  const auto slot_of = [&](std::uint32_t inst, std::uint32_t position) {
    const std::uint32_t local = by_index ? indices[position] - lo : position;
    return inst * span + local;
  };
  primitive_vertices_.clear();
  for (std::uint32_t inst = 0; inst < call.instance_count; ++inst) {
    if (pipeline.primitive == Primitive::triangles) {
      for (std::uint32_t i = 0; i + 2 < count; i += 3)
        for (std::uint32_t k = 0; k < 3; ++k) primitive_vertices_.push_back(slot_of(inst, i + k));
    } else {
      for (std::uint32_t i = 0; i + 2 < count; ++i) {
        const bool odd = (i & 1u) != 0;
        primitive_vertices_.push_back(slot_of(inst, odd ? i + 1 : i));
        primitive_vertices_.push_back(slot_of(inst, odd ? i : i + 1));
        primitive_vertices_.push_back(slot_of(inst, i + 2));
      }
    }
  }

  // ---- clipping and set-up, in submission order ----
  const std::uint32_t nv = std::min(stages.varyings, kMaxVaryings);
  std::array<Plane, 8> plane_store{};
  const std::uint32_t plane_count = clip_planes(pipeline.depth.clamp, plane_store);
  const std::span<const Plane> planes(plane_store.data(), plane_count);
  const float half_w = static_cast<float>(st.viewport.width) * 0.5f;
  const float half_h = static_cast<float>(st.viewport.height) * 0.5f;
  const float centre_x = static_cast<float>(st.viewport.x) + half_w;
  const float centre_y = static_cast<float>(st.viewport.y) + half_h;
  triangles_.clear();
  triangle_varyings_.clear();

  const auto setup = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    Triangle t;
    std::array<const ClipVertex*, 3> v{&a, &b, &c};
    for (std::size_t i = 0; i < 3; ++i) {
      const Float4& p = v[i]->position;
      const float inv_w = 1.0f / p[3];
      // GL's viewport transform: x_w = x_ndc * (w/2) + (x + w/2), z_w = z_ndc / 2 + 1/2.
      const float xw = p[0] * inv_w * half_w + centre_x;
      const float yw = p[1] * inv_w * half_h + centre_y;
      t.wx[i] = xw;
      t.wy[i] = yw;
      t.x[i] = std::llrint(static_cast<double>(xw) * static_cast<double>(kSubpixel));
      t.y[i] = std::llrint(static_cast<double>(yw) * static_cast<double>(kSubpixel));
      t.z[i] = p[2] * inv_w * 0.5f + 0.5f;
      t.inv_w[i] = inv_w;
    }
    t.area2 = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
    if (t.area2 == 0) return;  // zero area after snapping: covers nothing
    const bool ccw = t.area2 > 0;
    t.front_facing = ccw == (pipeline.raster.front_face == FrontFace::ccw);
    if ((pipeline.raster.cull == CullMode::back && !t.front_facing) ||
        (pipeline.raster.cull == CullMode::front && t.front_facing))
      return;
    if (!ccw) {  // rasterise counter-clockwise only
      std::swap(v[1], v[2]);
      std::swap(t.x[1], t.x[2]);
      std::swap(t.y[1], t.y[2]);
      std::swap(t.z[1], t.z[2]);
      std::swap(t.inv_w[1], t.inv_w[2]);
      std::swap(t.wx[1], t.wx[2]);
      std::swap(t.wy[1], t.wy[2]);
      t.area2 = -t.area2;
    }
    const double wa = (static_cast<double>(t.wx[1]) - t.wx[0]) * (static_cast<double>(t.wy[2]) - t.wy[0]) -
                      (static_cast<double>(t.wx[2]) - t.wx[0]) * (static_cast<double>(t.wy[1]) - t.wy[0]);
    // Interpolation uses the unsnapped positions, as GL's attribute planes do; a triangle whose
    // float area vanishes but whose snapped one does not falls back to the snapped weights.
    t.inv_area = wa > 0.0 ? 1.0 / wa : 0.0;
    const std::int64_t mnx = std::min({t.x[0], t.x[1], t.x[2]}), mxx = std::max({t.x[0], t.x[1], t.x[2]});
    const std::int64_t mny = std::min({t.y[0], t.y[1], t.y[2]}), mxy = std::max({t.y[0], t.y[1], t.y[2]});
    // Pixel i's centre is at i*256 + 128.
    const std::int64_t px0 = -floor_div(-(mnx - kHalfPixel), kSubpixel), px1 = floor_div(mxx - kHalfPixel, kSubpixel);
    const std::int64_t py0 = -floor_div(-(mny - kHalfPixel), kSubpixel), py1 = floor_div(mxy - kHalfPixel, kSubpixel);
    t.min_x = static_cast<std::int32_t>(std::max<std::int64_t>(px0, clip_x0));
    t.max_x = static_cast<std::int32_t>(std::min<std::int64_t>(px1, clip_x1));
    t.min_y = static_cast<std::int32_t>(std::max<std::int64_t>(py0, clip_y0));
    t.max_y = static_cast<std::int32_t>(std::min<std::int64_t>(py1, clip_y1));
    if (t.min_x > t.max_x || t.min_y > t.max_y) return;
    t.varyings = static_cast<std::uint32_t>(triangle_varyings_.size());
    for (std::size_t i = 0; i < 3; ++i)
      for (std::uint32_t k = 0; k < nv; ++k) triangle_varyings_.push_back(v[i]->varyings[k]);
    triangles_.push_back(t);
  };

  std::array<ClipVertex, kMaxClipVertices> poly{};
  for (std::size_t p = 0; p + 2 < primitive_vertices_.size(); p += 3) {
    bool all_inside = true, all_outside_one = false;
    for (const Plane& pl : planes) {
      std::uint32_t outside = 0;
      for (std::size_t k = 0; k < 3; ++k)
        if (distance(pl, vertices_[primitive_vertices_[p + k]].position) < 0.0f) ++outside;
      all_inside = all_inside && outside == 0;
      all_outside_one = all_outside_one || outside == 3;
    }
    if (all_outside_one) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      const VertexOutput& o = vertices_[primitive_vertices_[p + k]];
      poly[k].position = o.position;
      poly[k].varyings = o.varyings;
    }
    if (all_inside) {
      setup(poly[0], poly[1], poly[2]);
      continue;
    }
    const std::size_t n = clip_polygon(poly, 3, planes, nv);
    for (std::size_t k = 1; k + 1 < n; ++k) setup(poly[0], poly[k], poly[k + 1]);
  }
  if (triangles_.empty()) return;

  // ---- binning: each tile lists the triangles touching it, in order ----
  const std::int32_t tiles_x = (static_cast<std::int32_t>(st.target_width) + kTileSize - 1) / kTileSize;
  const std::int32_t tiles_y = (static_cast<std::int32_t>(st.target_height) + kTileSize - 1) / kTileSize;
  const auto tile_count = static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y);
  if (tile_triangles_.size() < tile_count) tile_triangles_.resize(tile_count);
  for (std::size_t i = 0; i < tile_count; ++i) tile_triangles_[i].clear();
  for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
    const Triangle& t = triangles_[i];
    for (std::int32_t ty = t.min_y / kTileSize; ty <= t.max_y / kTileSize; ++ty)
      for (std::int32_t tx = t.min_x / kTileSize; tx <= t.max_x / kTileSize; ++tx)
        tile_triangles_[static_cast<std::size_t>(ty * tiles_x + tx)].push_back(i);
  }

  // ---- per tile: coverage, depth, fragment kernel, blending ----
  const bool depth_bound = st.depth.image.bound();
  const bool depth_test = pipeline.depth.test && depth_bound;  // GL writes depth only while testing
  const bool depth_write = depth_test && pipeline.depth.write;
  const Format depth_format = st.depth.image.format;
  const std::uint32_t outputs = stages.fragment ? std::min(pipeline.color_targets, st.color_count) : 0;

  const auto raster_tile = [&](std::uint32_t tile) {
    const std::int32_t tx0 = static_cast<std::int32_t>(tile % static_cast<std::uint32_t>(tiles_x)) * kTileSize;
    const std::int32_t ty0 = static_cast<std::int32_t>(tile / static_cast<std::uint32_t>(tiles_x)) * kTileSize;
    FragmentInput in;
    FragmentOutput out;
    for (const std::uint32_t ti : tile_triangles_[tile]) {
      const Triangle& t = triangles_[ti];
      const std::int32_t x0 = std::max(t.min_x, tx0), x1 = std::min(t.max_x, tx0 + kTileSize - 1);
      const std::int32_t y0 = std::max(t.min_y, ty0), y1 = std::min(t.max_y, ty0 + kTileSize - 1);
      if (x0 > x1 || y0 > y1) continue;
      // Edge e runs from vertex e+1 to e+2 and weighs vertex e. Top-left rule (y up, interior on
      // the left of a counter-clockwise edge): a left edge goes down (dy < 0), a top edge goes
      // left (dy == 0, dx < 0); pixels exactly on any other edge belong to the neighbour.
      std::array<std::int64_t, 3> step_x{}, step_y{}, row{}, bias{};
      for (std::size_t e = 0; e < 3; ++e) {
        const std::size_t a = (e + 1) % 3, b = (e + 2) % 3;
        const std::int64_t dx = t.x[b] - t.x[a], dy = t.y[b] - t.y[a];
        const std::int64_t px = std::int64_t{x0} * kSubpixel + kHalfPixel, py = std::int64_t{y0} * kSubpixel + kHalfPixel;
        row[e] = dx * (py - t.y[a]) - dy * (px - t.x[a]);
        step_x[e] = -dy * kSubpixel;
        step_y[e] = dx * kSubpixel;
        bias[e] = (dy < 0 || (dy == 0 && dx < 0)) ? 0 : -1;
      }
      const double inv_area_snapped = 1.0 / static_cast<double>(t.area2);
      const double x0w = t.wx[0], y0w = t.wy[0], x1w = t.wx[1], y1w = t.wy[1], x2w = t.wx[2], y2w = t.wy[2];
      const Float4* tv = triangle_varyings_.data() + t.varyings;
      for (std::int32_t y = y0; y <= y1; ++y) {
        std::array<std::int64_t, 3> e = row;
        for (std::int32_t x = x0; x <= x1; ++x, e[0] += step_x[0], e[1] += step_x[1], e[2] += step_x[2]) {
          if (e[0] + bias[0] < 0 || e[1] + bias[1] < 0 || e[2] + bias[2] < 0) continue;
          // Barycentric weights of the pixel centre in the unsnapped triangle (exact edge
          // functions decided coverage; these only weigh attributes).
          std::array<float, 3> l{};
          if (t.inv_area > 0.0) {
            const double cx = x + 0.5, cy = y + 0.5;
            const double l1 = ((x0w - x2w) * (cy - y2w) - (y0w - y2w) * (cx - x2w)) * t.inv_area;
            const double l2 = ((x1w - x0w) * (cy - y0w) - (y1w - y0w) * (cx - x0w)) * t.inv_area;
            l = {static_cast<float>(1.0 - l1 - l2), static_cast<float>(l1), static_cast<float>(l2)};
          } else {
            l = {static_cast<float>(static_cast<double>(e[0]) * inv_area_snapped),
                 static_cast<float>(static_cast<double>(e[1]) * inv_area_snapped),
                 static_cast<float>(static_cast<double>(e[2]) * inv_area_snapped)};
          }
          const auto ux = static_cast<std::uint32_t>(x), uy = static_cast<std::uint32_t>(y);
          // Interpolation as a0 + l1 (a1 - a0) + l2 (a2 - a0), like GL's plane equations: an
          // attribute equal at the three vertices comes out exactly.
          const float z = t.z[0] + l[1] * (t.z[1] - t.z[0]) + l[2] * (t.z[2] - t.z[0]);
          const float zd = depth_bound ? depth_value(depth_format, z) : z;
          if (depth_test && !depth_passes(pipeline.depth.compare, zd, st.depth.image.read<float>(ux, uy, st.depth.layer)))
            continue;
          if (stages.fragment) {
            const std::array<float, 3> q{l[0] * t.inv_w[0], l[1] * t.inv_w[1], l[2] * t.inv_w[2]};
            const float s = q[0] + q[1] + q[2];
            const float b1 = q[1] / s, b2 = q[2] / s;
            in.x = static_cast<float>(x) + 0.5f;
            in.y = static_cast<float>(y) + 0.5f;
            in.z = std::fmin(std::fmax(z, 0.0f), 1.0f);
            in.w = s;
            in.front_facing = t.front_facing;
            for (std::uint32_t k = 0; k < nv; ++k)
              for (std::size_t c = 0; c < 4; ++c)
                in.varyings[k][c] = tv[k][c] + b1 * (tv[nv + k][c] - tv[k][c]) + b2 * (tv[2 * nv + k][c] - tv[k][c]);
            out = FragmentOutput{};
            stages.fragment(bindings, in, out);
            if (out.discard) continue;
          }
          if (depth_write) st.depth.image.write(ux, uy, st.depth.layer, zd);
          for (std::uint32_t k = 0; k < outputs; ++k)
            write_color(st.colors[k], pipeline.blend[k], ux, uy, out.colors[k]);
        }
        for (std::size_t k = 0; k < 3; ++k) row[k] += step_y[k];
      }
    }
  };
  const auto run_tiles = [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t tile = b; tile < e; ++tile)
      if (!tile_triangles_[tile].empty()) raster_tile(tile);
  };
  if (jobs_ != nullptr)
    jobs_->parallel_for(static_cast<std::uint32_t>(tile_count), 1, run_tiles);
  else
    run_tiles(0, static_cast<std::uint32_t>(tile_count));
}

}  // namespace brume::rhi::null_raster

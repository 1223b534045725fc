// Accessor decoding with bounds checks before every read (the loader's fuzzing surface).
#include "accessor_reader.hpp"

#include <algorithm>
#include <cstring>

#include "json_fields.hpp"

namespace brume::assets {
namespace {

using nlohmann::json;
namespace jf = json_fields;
constexpr int kRange = code(AssetErrc::accessor_out_of_range);

int component_size(std::int64_t type) {
  switch (type) {
    case 5120: case 5121: return 1;  // BYTE, UNSIGNED_BYTE
    case 5122: case 5123: return 2;  // SHORT, UNSIGNED_SHORT
    case 5125: case 5126: return 4;  // UNSIGNED_INT, FLOAT
    default: return 0;
  }
}

int type_components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// glTF 2.0 section 3.11: normalised integers map to [0, 1] or [-1, 1] with the max() clamp.
float decode_component(const std::uint8_t* p, std::int64_t type, bool normalized) {
  switch (type) {
    case 5120: { std::int8_t v; std::memcpy(&v, p, 1); return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v); }
    case 5121: { std::uint8_t v; std::memcpy(&v, p, 1); return normalized ? float(v) / 255.0f : float(v); }
    case 5122: { std::int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v); }
    case 5123: { std::uint16_t v; std::memcpy(&v, p, 2); return normalized ? float(v) / 65535.0f : float(v); }
    case 5125: { std::uint32_t v; std::memcpy(&v, p, 4); return normalized ? float(double(v) / 4294967295.0) : float(v); }
    default: { float v; std::memcpy(&v, p, 4); return v; }
  }
}

std::uint32_t decode_index(const std::uint8_t* p, std::int64_t type) {
  switch (type) {
    case 5121: return *p;
    case 5123: { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
    default: { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
  }
}

struct Layout {
  std::int64_t component_type = 0;
  int components = 0;
  bool normalized = false;
  std::size_t count = 0;
  std::span<const std::uint8_t> view;  // empty when the accessor has no bufferView (all zeros)
  std::size_t offset = 0;
  std::size_t stride = 0;
  const json* sparse = nullptr;
};

Result<Layout> layout(const BufferSource& src, std::int64_t accessor, const std::string& where) {
  const json& root = *src.root;
  const json* accessors = jf::find(root, "accessors");
  const std::size_t n_acc = accessors != nullptr && accessors->is_array() ? accessors->size() : 0;
  BRUME_TRY(jf::check_index(accessor, n_acc, where + ": accessor", "accessors"));
  const json& a = (*accessors)[static_cast<std::size_t>(accessor)];
  const std::string aw = fmt::format("{} (accessors[{}])", where, accessor);
  Layout l;
  auto ct = jf::integer(a, aw, "componentType", std::nullopt);
  if (!ct) return ct.error();
  l.component_type = *ct;
  const int csize = component_size(l.component_type);
  if (csize == 0) return make_error(jf::kInvalid, "{}.componentType = {}: not a glTF component type", aw, l.component_type);
  const json* type = jf::find(a, "type");
  l.components = type != nullptr && type->is_string() ? type_components(type->get<std::string>()) : 0;
  if (l.components == 0) return make_error(jf::kInvalid, "{}.type: missing or not a glTF accessor type", aw);
  const json* norm = jf::find(a, "normalized");
  l.normalized = norm != nullptr && norm->is_boolean() && norm->get<bool>();
  auto count = jf::integer(a, aw, "count", std::nullopt, 1);
  if (!count) return count.error();
  // 2^28 elements (>1 GiB of floats) is beyond any buffer a glTF may hold (offsets are uint32).
  if (*count > (std::int64_t(1) << 28)) return make_error(kRange, "{}.count = {}: implausibly large", aw, *count);
  l.count = static_cast<std::size_t>(*count);
  auto offset = jf::integer(a, aw, "byteOffset", 0);
  if (!offset) return offset.error();
  l.offset = static_cast<std::size_t>(*offset);
  const std::size_t elem = static_cast<std::size_t>(csize) * static_cast<std::size_t>(l.components);
  l.stride = elem;
  if (const json* bv = jf::find(a, "bufferView"); bv != nullptr) {
    auto view_index = jf::integer(a, aw, "bufferView", std::nullopt);
    if (!view_index) return view_index.error();
    auto bytes = buffer_view_bytes(src, *view_index, aw);
    if (!bytes) return bytes.error();
    l.view = *bytes;
    const json& view = (*jf::find(root, "bufferViews"))[static_cast<std::size_t>(*view_index)];
    auto stride = jf::integer(view, fmt::format("bufferViews[{}]", *view_index), "byteStride", 0);
    if (!stride) return stride.error();
    if (*stride != 0) {
      if (static_cast<std::size_t>(*stride) < elem) {
        return make_error(kRange, "{}: bufferViews[{}].byteStride = {} is smaller than one element ({} bytes)", aw,
                          *view_index, *stride, elem);
      }
      l.stride = static_cast<std::size_t>(*stride);
    }
    const std::size_t last = l.offset + l.stride * (l.count - 1) + elem;
    if (last > l.view.size()) {
      return make_error(kRange, "{}: {} elements of {} bytes from byteOffset {} need {} bytes; bufferViews[{}] has {}", aw,
                        l.count, elem, l.offset, last, *view_index, l.view.size());
    }
  } else if (jf::find(a, "sparse") == nullptr) {
    return make_error(kRange, "{}: no bufferView and not sparse (zero-filled attributes are not useful here)", aw);
  }
  l.sparse = jf::find(a, "sparse");
  return l;
}

// Applies a sparse substitution: values[indices[i]] = sparse_values[i].
template <class Store>
Status apply_sparse(const BufferSource& src, const Layout& l, const std::string& where, Store&& store) {
  const json& s = *l.sparse;
  const std::string sw = where + ".sparse";
  auto count = jf::integer(s, sw, "count", std::nullopt, 1);
  if (!count) return count.error();
  if (static_cast<std::size_t>(*count) > l.count) {
    return make_error(kRange, "{}.count = {}: more than the accessor's {} elements", sw, *count, l.count);
  }
  const json& idx = jf::object_or_empty(s, "indices");
  const json& val = jf::object_or_empty(s, "values");
  auto iview = jf::integer(idx, sw + ".indices", "bufferView", std::nullopt);
  if (!iview) return iview.error();
  auto ioff = jf::integer(idx, sw + ".indices", "byteOffset", 0);
  if (!ioff) return ioff.error();
  auto itype = jf::integer(idx, sw + ".indices", "componentType", std::nullopt);
  if (!itype) return itype.error();
  if (*itype != 5121 && *itype != 5123 && *itype != 5125) {
    return make_error(jf::kInvalid, "{}.indices.componentType = {}: must be an unsigned type", sw, *itype);
  }
  auto vview = jf::integer(val, sw + ".values", "bufferView", std::nullopt);
  if (!vview) return vview.error();
  auto voff = jf::integer(val, sw + ".values", "byteOffset", 0);
  if (!voff) return voff.error();
  auto ibytes = buffer_view_bytes(src, *iview, sw + ".indices");
  if (!ibytes) return ibytes.error();
  auto vbytes = buffer_view_bytes(src, *vview, sw + ".values");
  if (!vbytes) return vbytes.error();
  const auto n = static_cast<std::size_t>(*count);
  const std::size_t isize = static_cast<std::size_t>(component_size(*itype));
  const std::size_t elem = static_cast<std::size_t>(component_size(l.component_type)) * static_cast<std::size_t>(l.components);
  if (static_cast<std::size_t>(*ioff) + n * isize > ibytes->size() || static_cast<std::size_t>(*voff) + n * elem > vbytes->size()) {
    return make_error(kRange, "{}: {} substitutions read past their buffer views", sw, n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t target = decode_index(ibytes->data() + static_cast<std::size_t>(*ioff) + i * isize, *itype);
    if (target >= l.count) return make_error(kRange, "{}.indices[{}] = {}: past the accessor's {} elements", sw, i, target, l.count);
    store(target, vbytes->data() + static_cast<std::size_t>(*voff) + i * elem);
  }
  return {};
}

}  // namespace

Result<std::span<const std::uint8_t>> buffer_view_bytes(const BufferSource& src, std::int64_t view, const std::string& where) {
  const json* views = jf::find(*src.root, "bufferViews");
  const std::size_t n_views = views != nullptr && views->is_array() ? views->size() : 0;
  BRUME_TRY(jf::check_index(view, n_views, where + ": bufferView", "bufferViews"));
  const json& v = (*views)[static_cast<std::size_t>(view)];
  const std::string vw = fmt::format("bufferViews[{}]", view);
  auto buffer = jf::integer(v, vw, "buffer", std::nullopt);
  if (!buffer) return buffer.error();
  BRUME_TRY(jf::check_index(*buffer, src.buffers.size(), vw + ".buffer", "buffers"));
  auto offset = jf::integer(v, vw, "byteOffset", 0);
  if (!offset) return offset.error();
  auto length = jf::integer(v, vw, "byteLength", std::nullopt, 1);
  if (!length) return length.error();
  const auto data = src.buffers[static_cast<std::size_t>(*buffer)];
  if (static_cast<std::uint64_t>(*offset) + static_cast<std::uint64_t>(*length) > data.size()) {
    return make_error(kRange, "{}: {}: bytes [{}, {}) exceed buffers[{}] ({} bytes)", where, vw, *offset, *offset + *length,
                      *buffer, data.size());
  }
  return data.subspan(static_cast<std::size_t>(*offset), static_cast<std::size_t>(*length));
}

Result<std::vector<float>> read_float_accessor(const BufferSource& src, std::int64_t accessor, int components,
                                               const std::string& where) {
  auto l = layout(src, accessor, where);
  if (!l) return l.error();
  if (l->components != components) {
    return make_error(jf::kInvalid, "{}: accessors[{}] has {} components, the attribute needs {}", where, accessor,
                      l->components, components);
  }
  if (l->component_type == 5126 && l->normalized) {
    return make_error(jf::kInvalid, "{}: accessors[{}] is a normalized FLOAT accessor, which glTF forbids", where, accessor);
  }
  const std::size_t csize = static_cast<std::size_t>(component_size(l->component_type));
  std::vector<float> out(l->count * static_cast<std::size_t>(components), 0.0f);
  if (!l->view.empty()) {
    for (std::size_t i = 0; i < l->count; ++i) {
      const std::uint8_t* e = l->view.data() + l->offset + i * l->stride;
      for (int c = 0; c < components; ++c) {
        out[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
            decode_component(e + static_cast<std::size_t>(c) * csize, l->component_type, l->normalized);
      }
    }
  }
  if (l->sparse != nullptr) {
    BRUME_TRY(apply_sparse(src, *l, fmt::format("{} (accessors[{}])", where, accessor),
                           [&](std::uint32_t target, const std::uint8_t* e) {
                             for (int c = 0; c < components; ++c) {
                               out[target * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
                                   decode_component(e + static_cast<std::size_t>(c) * csize, l->component_type,
                                                    l->normalized);
                             }
                           }));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!std::isfinite(out[i])) {
      return make_error(code(AssetErrc::non_finite), "{}: element {} component {} is {}", where,
                        i / static_cast<std::size_t>(components), i % static_cast<std::size_t>(components), out[i]);
    }
  }
  return out;
}

Result<std::vector<std::uint32_t>> read_index_accessor(const BufferSource& src, std::int64_t accessor,
                                                       const std::string& where) {
  auto l = layout(src, accessor, where);
  if (!l) return l.error();
  if (l->components != 1 || (l->component_type != 5121 && l->component_type != 5123 && l->component_type != 5125)) {
    return make_error(jf::kInvalid, "{}: accessors[{}] must be SCALAR of an unsigned integer type", where, accessor);
  }
  std::vector<std::uint32_t> out(l->count, 0);
  if (!l->view.empty()) {
    for (std::size_t i = 0; i < l->count; ++i) out[i] = decode_index(l->view.data() + l->offset + i * l->stride, l->component_type);
  }
  if (l->sparse != nullptr) {
    BRUME_TRY(apply_sparse(src, *l, fmt::format("{} (accessors[{}])", where, accessor),
                           [&](std::uint32_t target, const std::uint8_t* e) { out[target] = decode_index(e, l->component_type); }));
  }
  return out;
}

}  // namespace brume::assets

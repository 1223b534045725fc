// The BRUME_media extension: density grids (raw floats in buffer views), participating media, LPV
// and cloud volumes, sky. An absent field takes the component's own default.
#include <algorithm>
#include <cstring>

#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

namespace {

Result<glm::vec3> bounds_corner(const json& obj, const std::string& w, const char* key) {
  const json& b = jf::object_or_empty(obj, "bounds");
  if (jf::find(b, key) == nullptr) return make_error(jf::kInvalid, "{}.bounds.{}: missing", w, key);
  return jf::vec<3>(b, w + ".bounds", key, glm::vec3(0.0f));
}

}  // namespace

Status load_media(const LoadContext& cx, SceneData& s) {
  const json& ext = jf::object_or_empty(jf::object_or_empty(cx.root, "extensions"), "BRUME_media");
  const std::string root_w = "extensions.BRUME_media";
  auto list = [&](const char* key) -> const json& {
    static const json kEmpty = json::array();
    const json* a = jf::find(ext, key);
    return a != nullptr && a->is_array() ? *a : kEmpty;
  };
  const json& grids = list("grids");
  for (std::size_t i = 0; i < grids.size(); ++i) {
    const std::string w = fmt::format("{}.grids[{}]", root_w, i);
    DensityGrid g;
    if (const json* n = jf::find(grids[i], "name"); n != nullptr && n->is_string()) g.name = n->get<std::string>();
    const json* size = jf::find(grids[i], "size");
    if (size == nullptr || !size->is_array() || size->size() != 3) return make_error(jf::kInvalid, "{}.size: expected 3 integers", w);
    std::size_t n = 1;
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(*size)[k].is_number_unsigned() || (*size)[k].get<std::uint64_t>() == 0 || (*size)[k].get<std::uint64_t>() > 4096) {
        return make_error(jf::kInvalid, "{}.size[{}]: expected an integer in [1, 4096]", w, k);
      }
      g.size[k] = (*size)[k].get<std::uint32_t>();
      n *= g.size[k];
    }
    auto view = jf::integer(grids[i], w, "bufferView", std::nullopt);
    if (!view) return view.error();
    auto bytes = buffer_view_bytes(cx.src, *view, w);
    if (!bytes) return bytes.error();
    if (bytes->size() < n * sizeof(float)) {
      return make_error(code(AssetErrc::accessor_out_of_range), "{}: {} cells need {} bytes, bufferViews[{}] has {}", w,
                        n, n * sizeof(float), *view, bytes->size());
    }
    g.values.resize(n);
    std::memcpy(g.values.data(), bytes->data(), n * sizeof(float));
    const Status v = validate(g);
    if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
    s.grids.push_back(std::move(g));
  }
  const json& media = list("media");
  for (std::size_t i = 0; i < media.size(); ++i) {
    const std::string w = fmt::format("{}.media[{}]", root_w, i);
    const json& mj = media[i];
    ParticipatingMedium m;
    auto kt = jf::vec<3>(mj, w, "extinction", m.extinction_per_m);
    if (!kt) return kt.error();
    m.extinction_per_m = *kt;
    auto albedo = jf::vec<3>(mj, w, "albedo", m.albedo);
    if (!albedo) return albedo.error();
    m.albedo = *albedo;
    auto g = jf::number_f(mj, w, "g", m.g);
    if (!g) return g.error();
    m.g = *g;
    if (const json* ph = jf::find(mj, "phase"); ph != nullptr) {
      if (*ph == "legendre") m.phase_mode = PhaseMode::legendre;
      else if (*ph == "exact") m.phase_mode = PhaseMode::exact;
      else return make_error(jf::kInvalid, "{}.phase = {}: expected \"legendre\" or \"exact\"", w, ph->dump());
    }
    auto order = jf::integer(mj, w, "legendreOrder", m.legendre_order);
    if (!order) return order.error();
    m.legendre_order = static_cast<int>(std::min<std::int64_t>(*order, 1 << 20));
    if (jf::find(mj, "bounds") != nullptr) {
      m.bounded = true;
      auto lo = bounds_corner(mj, w, "min");
      if (!lo) return lo.error();
      auto hi = bounds_corner(mj, w, "max");
      if (!hi) return hi.error();
      m.bounds_min_m = *lo;
      m.bounds_max_m = *hi;
    }
    const Status v = validate(m);
    if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
    s.media.push_back(m);
  }
  const json& lpv = list("lpvVolumes");
  for (std::size_t i = 0; i < lpv.size(); ++i) {
    const std::string w = fmt::format("{}.lpvVolumes[{}]", root_w, i);
    LpvVolume v;
    auto lo = bounds_corner(lpv[i], w, "min");
    if (!lo) return lo.error();
    auto hi = bounds_corner(lpv[i], w, "max");
    if (!hi) return hi.error();
    v.bounds_min_m = *lo;
    v.bounds_max_m = *hi;
    const json* res = jf::find(lpv[i], "resolution");
    if (res == nullptr || !res->is_array() || res->size() != 3) return make_error(jf::kInvalid, "{}.resolution: expected 3 integers", w);
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(*res)[k].is_number_unsigned()) return make_error(jf::kInvalid, "{}.resolution[{}]: expected an integer", w, k);
      v.resolution[k] = static_cast<std::uint32_t>(std::min<std::uint64_t>((*res)[k].get<std::uint64_t>(), 1u << 20));
    }
    auto it = jf::integer(lpv[i], w, "propagationIterations", v.propagation_iterations);
    if (!it) return it.error();
    v.propagation_iterations = static_cast<std::uint32_t>(std::min<std::int64_t>(*it, 1 << 20));
    if (const json* mode = jf::find(lpv[i], "boundsMode"); mode != nullptr) {
      if (*mode == "fixed") v.bounds_mode = LpvBoundsMode::fixed;
      else if (*mode == "follow") v.bounds_mode = LpvBoundsMode::follow;
      else return make_error(jf::kInvalid, "{}.boundsMode = {}: expected \"fixed\" or \"follow\"", w, mode->dump());
    }
    auto margin = jf::integer(lpv[i], w, "followMarginCells", v.follow_margin_cells);
    if (!margin) return margin.error();
    v.follow_margin_cells = static_cast<std::uint32_t>(std::min<std::int64_t>(*margin, 1 << 20));
    const Status st = validate(v);
    if (!st) return make_error(jf::kInvalid, "{}: {}", w, st.error().message);
    s.lpv_volumes.push_back(v);
  }
  const json& clouds = list("cloudVolumes");
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    const std::string w = fmt::format("{}.cloudVolumes[{}]", root_w, i);
    CloudVolume c;
    auto lo = bounds_corner(clouds[i], w, "min");
    if (!lo) return lo.error();
    auto hi = bounds_corner(clouds[i], w, "max");
    if (!hi) return hi.error();
    c.bounds_min_m = *lo;
    c.bounds_max_m = *hi;
    auto grid = jf::integer(clouds[i], w, "densityGrid", std::nullopt);
    if (!grid) return grid.error();
    BRUME_TRY(jf::check_index(*grid, s.grids.size(), w + ".densityGrid", "grids"));
    c.density_grid = static_cast<std::int32_t>(*grid);
    auto kt = jf::number_f(clouds[i], w, "extinction", c.extinction_per_m);
    if (!kt) return kt.error();
    c.extinction_per_m = *kt;
    auto albedo = jf::number_f(clouds[i], w, "albedo", c.albedo);
    if (!albedo) return albedo.error();
    c.albedo = *albedo;
    auto g = jf::number_f(clouds[i], w, "g", c.g);
    if (!g) return g.error();
    c.g = *g;
    const Status st = validate(c);
    if (!st) return make_error(jf::kInvalid, "{}: {}", w, st.error().message);
    s.cloud_volumes.push_back(c);
  }
  if (const json* sky = jf::find(ext, "sky"); sky != nullptr) {
    const std::string w = root_w + ".sky";
    auto zenith = jf::vec<3>(*sky, w, "zenithRadiance", glm::vec3(0.0f));
    if (!zenith) return zenith.error();
    auto horizon = jf::vec<3>(*sky, w, "horizonRadiance", glm::vec3(0.0f));
    if (!horizon) return horizon.error();
    Sky k{*zenith, *horizon};
    const Status st = validate(k);
    if (!st) return make_error(jf::kInvalid, "{}: {}", w, st.error().message);
    s.sky = k;
  }
  return {};
}

}  // namespace brume::assets::gltf_load

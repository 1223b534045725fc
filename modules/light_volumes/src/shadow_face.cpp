// ShadowFace construction (checked), texel <-> world in double, tile extraction from a depth array readback.
#include "brume/light_volumes/shadow_face.hpp"

#include <cmath>
#include <glm/matrix.hpp>

#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/render/shadow_constants.h"

namespace brume::light_volumes {

Result<ShadowFace> make_shadow_face(const glm::mat4& view_proj, std::uint32_t resolution, std::span<const float> depth,
                                    bool orthographic, glm::dvec3 light, std::string_view where) {
  if (resolution < 2)
    return make_error(LightVolumesErrc::bad_shadow_face, "{}: resolution {} must be >= 2", where, resolution);
  if (depth.size() != std::size_t{resolution} * resolution)
    return make_error(LightVolumesErrc::bad_shadow_face, "{}: {} depth texels for resolution {} (want {})", where,
                      depth.size(), resolution, std::size_t{resolution} * resolution);
  for (std::size_t i = 0; i < depth.size(); ++i)
    if (!(depth[i] >= 0.0f && depth[i] <= 1.0f))
      return make_error(LightVolumesErrc::bad_shadow_face, "{}: depth[{}] (texel {}, {}) = {} must lie in [0, 1]",
                        where, i, i % resolution, i / resolution, depth[i]);
  ShadowFace f;
  f.view_proj = glm::dmat4(view_proj);
  const double det = glm::determinant(f.view_proj);
  if (!std::isfinite(det) || det == 0.0)
    return make_error(LightVolumesErrc::bad_shadow_face, "{}: view_proj is singular or not finite", where);
  f.inv_view_proj = glm::inverse(f.view_proj);
  f.resolution = resolution;
  f.depth.assign(depth.begin(), depth.end());
  f.orthographic = orthographic;
  f.light = light;
  if (!orthographic) {
    const glm::dvec4 c = f.view_proj * glm::dvec4(light, 1.0);
    // The apex maps to clip w = 0 (the centre of projection); anything else is not this face's light.
    const double scale = glm::length(glm::dvec4(f.view_proj[3])) + 1.0;
    if (!(std::abs(c.w) <= 1e-4 * scale))
      return make_error(LightVolumesErrc::bad_shadow_face,
                        "{}: light ({}, {}, {}) is not the centre of projection of view_proj (clip w = {})", where,
                        light.x, light.y, light.z, c.w);
  }
  return f;
}

Result<ShadowFace> shadow_face_from_record(const render::ShadowRecord& record, int face, std::span<const float> layers,
                                           std::uint32_t size, std::string_view where) {
  if (face < 0 || face >= record.info.z || face >= BRUME_SHADOW_MAX_FACES)
    return make_error(LightVolumesErrc::bad_shadow_face, "{}: face {} outside the record's {} faces", where, face,
                      record.info.z);
  const auto r = static_cast<std::uint32_t>(record.extent.x);
  if (r < 2 || size < r || size % r != 0)
    return make_error(LightVolumesErrc::bad_shadow_face, "{}: resolution {} does not tile a {} array", where, r, size);
  // shadow_tile(): tiles of a (size / r)^2 grid per layer, row by row from the bottom, face f at tile info.w + f.
  const std::uint32_t per_row = size / r;
  const auto tile = static_cast<std::uint32_t>(record.info.w + face);
  const std::uint32_t in_layer = tile % (per_row * per_row);
  const std::uint32_t layer = static_cast<std::uint32_t>(record.extent.w) + tile / (per_row * per_row);
  const std::size_t layer_texels = std::size_t{size} * size;
  if (layers.size() < (layer + 1) * layer_texels)
    return make_error(LightVolumesErrc::bad_shadow_face, "{}: face {} lies on layer {}, past the {} layers given",
                      where, face, layer, layers.size() / layer_texels);
  const std::uint32_t x0 = (in_layer % per_row) * r, y0 = (in_layer / per_row) * r;
  std::vector<float> texels(std::size_t{r} * r);
  for (std::uint32_t y = 0; y < r; ++y)
    for (std::uint32_t x = 0; x < r; ++x)
      texels[std::size_t{y} * r + x] = layers[layer * layer_texels + std::size_t{y0 + y} * size + x0 + x];
  const bool ortho = record.info.y == BRUME_SHADOW_DIRECTIONAL;
  return make_shadow_face(record.view_proj[face], r, texels, ortho, glm::dvec3(glm::vec3(record.light)), where);
}

glm::dvec3 texel_world(const ShadowFace& face, double x, double y, double depth) {
  const double r = face.resolution;
  const glm::dvec4 ndc(2.0 * (x + 0.5) / r - 1.0, 2.0 * (y + 0.5) / r - 1.0, 2.0 * depth - 1.0, 1.0);
  const glm::dvec4 w = face.inv_view_proj * ndc;
  return glm::dvec3(w) / w.w;
}

glm::dvec4 face_coordinates(const ShadowFace& face, glm::dvec3 p) {
  const glm::dvec4 c = face.view_proj * glm::dvec4(p, 1.0);
  const double r = face.resolution;
  return {(c.x / c.w * 0.5 + 0.5) * r, (c.y / c.w * 0.5 + 0.5) * r, c.z / c.w * 0.5 + 0.5, c.w};
}

}  // namespace brume::light_volumes

// CloudMedium validation and its construction from the scene's CloudVolume and DensityGrid.
#include "brume/clouds/cloud_medium.hpp"

#include <cmath>

#include "brume/clouds/clouds_error.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/density_grid.hpp"

namespace brume::clouds {

namespace {

Error medium_error(std::string_view what) {
  return make_error(code(CloudsErrc::invalid_medium), "cloud medium: {}", what);
}

}  // namespace

Status validate(const CloudMedium& m) {
  for (int a = 0; a < 3; ++a) {
    if (m.size[static_cast<std::size_t>(a)] < 1)
      return make_error(code(CloudsErrc::invalid_medium), "cloud medium: size: 0 voxels along {}", "xyz"[a]);
    if (!std::isfinite(m.spacing_m[a]) || m.spacing_m[a] <= 0.0)
      return make_error(code(CloudsErrc::invalid_medium), "cloud medium: spacing_m: {} along {} (must be finite and > 0)",
                        m.spacing_m[a], "xyz"[a]);
    if (!std::isfinite(m.origin_m[a]))
      return make_error(code(CloudsErrc::invalid_medium), "cloud medium: origin_m: {} along {} (must be finite)",
                        m.origin_m[a], "xyz"[a]);
  }
  if (m.extinction.size() != m.voxel_count())
    return make_error(code(CloudsErrc::invalid_medium), "cloud medium: extinction: {} values for {} voxels",
                      m.extinction.size(), m.voxel_count());
  for (std::size_t i = 0; i < m.extinction.size(); ++i) {
    if (!std::isfinite(m.extinction[i]) || m.extinction[i] < 0.0f)
      return make_error(code(CloudsErrc::invalid_medium), "cloud medium: extinction[{}]: {} (must be finite and >= 0)", i,
                        m.extinction[i]);
  }
  if (!std::isfinite(m.albedo) || m.albedo < 0.0 || m.albedo > 1.0)
    return make_error(code(CloudsErrc::invalid_medium), "cloud medium: albedo: {} (must be in [0, 1])", m.albedo);
  if (!std::isfinite(m.g) || std::abs(m.g) >= 1.0)
    return make_error(code(CloudsErrc::invalid_medium), "cloud medium: g: {} (must be in (-1, 1))", m.g);
  return {};
}

Result<CloudMedium> medium_from_scene(const scene::CloudVolume& volume, const scene::DensityGrid& grid) {
  if (auto s = scene::validate(volume); !s.ok()) return medium_error("CloudVolume: " + s.error().message);
  if (auto s = scene::validate(grid); !s.ok()) return medium_error("DensityGrid: " + s.error().message);
  CloudMedium m;
  m.size = {grid.size[0], grid.size[1], grid.size[2]};
  m.origin_m = glm::dvec3(volume.bounds_min_m);
  const glm::dvec3 extent = glm::dvec3(volume.bounds_max_m) - glm::dvec3(volume.bounds_min_m);
  m.spacing_m = extent / glm::dvec3(m.size[0], m.size[1], m.size[2]);
  m.extinction.resize(grid.values.size());
  for (std::size_t i = 0; i < grid.values.size(); ++i) m.extinction[i] = grid.values[i] * volume.extinction_per_m;
  m.albedo = volume.albedo;
  m.g = volume.g;
  BRUME_TRY(validate(m));
  return m;
}

}  // namespace brume::clouds

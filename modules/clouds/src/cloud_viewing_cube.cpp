// The cloud and the sky around a point, binned into the 96 directions.
#include "brume/clouds/cloud_viewing_cube.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"

namespace brume::clouds {

Result<ViewingCube> render_viewing_cube(const GatherFields& f, const CloudLighting& l, const glm::dvec3& point,
                                        const ViewingCubeSettings& s) {
  auto cubes = render_viewing_cube_channels(f, std::span<const CloudLighting>(&l, 1), point, s);
  if (!cubes.ok()) return cubes.error();
  return (*cubes)[0];
}

Result<std::array<ViewingCube, 3>> render_viewing_cube_channels(const GatherFields& f, std::span<const CloudLighting> lighting,
                                                               const glm::dvec3& point, const ViewingCubeSettings& s) {
  if (s.subcells < 1 || s.subcells > 16)
    return make_error(code(CloudsErrc::invalid_settings), "viewing cube: subcells: {} (must be in 1..16)", s.subcells);
  BRUME_TRY(validate(s.gather));
  if (!(std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z)))
    return make_error(code(CloudsErrc::invalid_settings), "viewing cube: point: not finite");
  if (f.medium == nullptr) return make_error(code(CloudsErrc::invalid_settings), "viewing cube: the gather fields have no medium");
  // A single lighting (render_viewing_cube) asks for channel 0 only.
  const std::size_t nc = std::min<std::size_t>(lighting.size(), f.channel_count);
  if (nc == 0) return make_error(code(CloudsErrc::invalid_settings), "viewing cube: no lighting for the channels");
  const double far = glm::length(f.medium->extent_m()) + glm::length(point - f.medium->origin_m) + 1.0;
  std::array<ViewingCube, 3> cubes{};
  const auto& bins = direction_bins();
  const int n = s.subcells;
  for (std::size_t j = 0; j < kDirectionBins; ++j) {
    const DirectionBin& b = bins[j];
    const double s0 = equal_angle_boundary(b.s), s1 = equal_angle_boundary(b.s + 1);
    const double t0 = equal_angle_boundary(b.t), t1 = equal_angle_boundary(b.t + 1);
    std::array<double, 3> sum{};
    double area = 0.0;
    for (int v = 0; v < n; ++v) {
      const double c0 = t0 + (t1 - t0) * v / n, c1 = t0 + (t1 - t0) * (v + 1) / n;
      for (int u = 0; u < n; ++u) {
        const double a0 = s0 + (s1 - s0) * u / n, a1 = s0 + (s1 - s0) * (u + 1) / n;
        const glm::dvec3 travel = glm::normalize(cube_face_point(b.face, 0.5 * (a0 + a1), 0.5 * (c0 + c1)));
        const double w = cube_face_solid_angle(a0, a1, c0, c1);
        const RayGather r = gather_ray(f, point, -travel, far, s.gather);
        for (std::size_t c = 0; c < nc; ++c) {
          double L = r.radiance[c];
          if (s.gather.sky_background) L += r.transmittance * sky_radiance(lighting[c], -travel);
          sum[c] += w * L;
        }
        area += w;
      }
    }
    for (std::size_t c = 0; c < nc; ++c) cubes[c].radiance[j] = sum[c] / area;
  }
  return cubes;
}

}  // namespace brume::clouds

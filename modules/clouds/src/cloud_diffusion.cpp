// Cell-centred assembly of the cloud's diffusion equation with Marshak ghost values at empty voxels.
#include "brume/clouds/cloud_diffusion.hpp"

#include "brume/clouds/clouds_error.hpp"

#include <cmath>

namespace brume::clouds {
namespace {

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Status validate(const CloudDiffusionInput& in) {
  for (std::size_t a = 0; a < 3; ++a) {
    if (in.size[a] < 1) return make_error(code(CloudsErrc::invalid_cloud_input), "size: {} voxels along {} (need at least 1)", in.size[a], "xyz"[a]);
    if (!(std::isfinite(in.spacing[a]) && in.spacing[a] > 0.0))
      return make_error(code(CloudsErrc::invalid_cloud_input), "spacing: {} along {} (must be finite and > 0)", in.spacing[a], "xyz"[a]);
  }
  const std::size_t n = static_cast<std::size_t>(in.size[0]) * in.size[1] * in.size[2];
  if (in.extinction.size() != n) return make_error(code(CloudsErrc::invalid_cloud_input), "extinction: {} values for {} voxels", in.extinction.size(), n);
  if (in.q0.size() != n) return make_error(code(CloudsErrc::invalid_cloud_input), "q0: {} values for {} voxels", in.q0.size(), n);
  if (!in.q1.empty() && in.q1.size() != n) return make_error(code(CloudsErrc::invalid_cloud_input), "q1: {} values for {} voxels", in.q1.size(), n);
  for (std::size_t p = 0; p < n; ++p) {
    if (!(std::isfinite(in.extinction[p]) && in.extinction[p] >= 0.0f))
      return make_error(code(CloudsErrc::invalid_cloud_input), "extinction: {} at voxel {} (must be finite and >= 0)", in.extinction[p], p);
    if (!std::isfinite(in.q0[p])) return make_error(code(CloudsErrc::invalid_cloud_input), "q0: not finite at voxel {}", p);
    if (!in.q1.empty() && !finite3(in.q1[p])) return make_error(code(CloudsErrc::invalid_cloud_input), "q1: not finite at voxel {}", p);
  }
  if (!(in.albedo >= 0.0 && in.albedo <= 1.0)) return make_error(code(CloudsErrc::invalid_cloud_input), "albedo: {} (must be in [0, 1])", in.albedo);
  if (!(in.g > -1.0 && in.g < 1.0)) return make_error(code(CloudsErrc::invalid_cloud_input), "g: {} (must be in (-1, 1))", in.g);
  if (!(std::isfinite(in.marshak_A) && in.marshak_A > 0.0))
    return make_error(code(CloudsErrc::invalid_cloud_input), "marshak_A: {} (must be finite and > 0)", in.marshak_A);
  if (!(std::isfinite(in.empty_extinction) && in.empty_extinction >= 0.0))
    return make_error(code(CloudsErrc::invalid_cloud_input), "empty_extinction: {} (must be finite and >= 0)", in.empty_extinction);
  return {};
}

DiffusionSystem assemble_cloud_diffusion(const CloudDiffusionInput& in) {
  DiffusionSystem s = make_empty_system(in.size);
  const std::size_t n = s.node_count();
  const double volume = in.spacing[0] * in.spacing[1] * in.spacing[2];
  std::vector<double> D(n, 0.0);
  std::vector<glm::dvec3> flux_q1(n, glm::dvec3(0.0));  // 3 D Q1
  for (std::size_t p = 0; p < n; ++p) {
    const double kappa = in.extinction[p];
    if (!(kappa > in.empty_extinction)) continue;
    s.active[p] = 1;
    D[p] = 1.0 / (3.0 * kappa * (1.0 - in.albedo * in.g));
    if (!in.q1.empty()) flux_q1[p] = 3.0 * D[p] * glm::dvec3(in.q1[p]);
    s.sink[p] = kappa * (1.0 - in.albedo) * volume;
    s.rhs[p] = static_cast<double>(in.q0[p]) * volume;
  }
  const std::size_t stride[3] = {1, in.size[0], static_cast<std::size_t>(in.size[0]) * in.size[1]};
  const double A = in.marshak_A;
  for (std::uint32_t k = 0; k < in.size[2]; ++k)
    for (std::uint32_t j = 0; j < in.size[1]; ++j)
      for (std::uint32_t i = 0; i < in.size[0]; ++i) {
        const std::size_t p = s.index(i, j, k);
        if (!s.active[p]) continue;
        const std::uint32_t at[3] = {i, j, k};
        for (std::size_t a = 0; a < 3; ++a) {
          const double h = in.spacing[a];
          const double area = volume / h;
          const int axis = static_cast<int>(a);
          // The + side: a link to a full neighbour (owned by this voxel) or a Marshak face.
          if (at[a] + 1 < in.size[a] && s.active[p + stride[a]]) {
            const std::size_t q = p + stride[a];
            const double Df = in.face_mean == FaceMean::harmonic ? 2.0 * D[p] * D[q] / (D[p] + D[q])
                                                                 : 0.5 * (D[p] + D[q]);
            s.link[a][p] = Df * area / h;
            const double f = 0.5 * (flux_q1[p][axis] + flux_q1[q][axis]);
            s.rhs[p] -= area * f;
            s.rhs[q] += area * f;
          } else {
            const double denom = 4.0 * A * D[p] + h;
            s.sink[p] += area * 2.0 * D[p] / denom;
            s.rhs[p] -= area * h * flux_q1[p][axis] / denom;
          }
          // The - side: only a Marshak face (a full neighbour there owns the link).
          if (at[a] == 0 || !s.active[p - stride[a]]) {
            const double denom = 4.0 * A * D[p] + h;
            s.sink[p] += area * 2.0 * D[p] / denom;
            s.rhs[p] += area * h * flux_q1[p][axis] / denom;
          }
        }
      }
  finalize_system(s);
  return s;
}

}  // namespace brume::clouds

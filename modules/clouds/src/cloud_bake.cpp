// The bake: incident radiance, the cloud's diffusion problem, the multigrid solve, the diffuse flux.
#include "brume/clouds/cloud_bake.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "brume/clouds/cloud_clear_air.hpp"
#include "brume/clouds/clouds_error.hpp"
#include "brume/jobs/job_system.hpp"

namespace brume::clouds {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Voxel-centre J from I0 and Q1: central differences of I0 between dense neighbours, one-sided
// where one neighbour is clear air; a voxel with no dense neighbour along an axis has no gradient
// along it (its diffuse flux there is the boundary's, which the gather does not need).
std::vector<glm::vec3> diffuse_flux(const CloudMedium& m, const CloudDiffusionInput& in, const std::vector<double>& phi,
                                    const std::vector<std::uint8_t>& dense) {
  std::vector<glm::vec3> J(m.voxel_count(), glm::vec3(0.0f));
  const std::int64_t stride[3] = {1, static_cast<std::int64_t>(m.size[0]),
                                  static_cast<std::int64_t>(m.size[0]) * m.size[1]};
  for (std::uint32_t z = 0; z < m.size[2]; ++z) {
    for (std::uint32_t y = 0; y < m.size[1]; ++y) {
      for (std::uint32_t x = 0; x < m.size[0]; ++x) {
        const std::size_t p = m.index(x, y, z);
        if (!dense[p]) continue;
        const std::uint32_t c[3] = {x, y, z};
        const double kappa = m.extinction[p];
        const double D = 1.0 / (3.0 * kappa * (1.0 - m.albedo * m.g));
        glm::dvec3 grad(0.0);
        for (int a = 0; a < 3; ++a) {
          const auto A = static_cast<std::size_t>(a);
          const bool lo = c[a] > 0 && dense[p - static_cast<std::size_t>(stride[a])];
          const bool hi = c[a] + 1 < m.size[A] && dense[p + static_cast<std::size_t>(stride[a])];
          const double h = m.spacing_m[a];
          if (lo && hi) {
            grad[a] = (phi[p + static_cast<std::size_t>(stride[a])] - phi[p - static_cast<std::size_t>(stride[a])]) / (2.0 * h);
          } else if (hi) {
            grad[a] = (phi[p + static_cast<std::size_t>(stride[a])] - phi[p]) / h;
          } else if (lo) {
            grad[a] = (phi[p] - phi[p - static_cast<std::size_t>(stride[a])]) / h;
          }
        }
        const glm::dvec3 q1 = in.q1.empty() ? glm::dvec3(0.0) : glm::dvec3(in.q1[p]);
        J[p] = glm::vec3(-D * grad + 3.0 * D * q1);
      }
    }
  }
  return J;
}

}  // namespace

Status validate(const CloudBakeSettings& s) {
  BRUME_TRY(validate(s.incident));
  if (!std::isfinite(s.empty_optical_depth) || s.empty_optical_depth < 0.0)
    return make_error(code(CloudsErrc::invalid_settings), "cloud bake: empty_optical_depth: {} (must be finite and >= 0)",
                      s.empty_optical_depth);
  if (s.clear_air_iterations > 2)
    return make_error(code(CloudsErrc::invalid_settings), "cloud bake: clear_air_iterations: {} (must be 0, 1 or 2)",
                      s.clear_air_iterations);
  if (s.clear_air_cube_subcells < 1 || s.clear_air_cube_subcells > 16)
    return make_error(code(CloudsErrc::invalid_settings), "cloud bake: clear_air_cube_subcells: {} (must be in 1..16)",
                      s.clear_air_cube_subcells);
  return {};
}

CloudMedium transport_medium(const CloudMedium& m, const CloudBakeSettings& s) {
  if (!s.delta_eddington) return m;
  CloudMedium t = m;
  // A backward-peaked phase (g <= 0) has no forward peak to truncate.
  const double f = m.g > 0.0 ? m.g * m.g : 0.0;
  const double keep = 1.0 - m.albedo * f;  // > 0: g < 1
  for (float& k : t.extinction) k = static_cast<float>(static_cast<double>(k) * keep);
  t.albedo = m.albedo * (1.0 - f) / keep;
  t.g = (m.g - f) / (1.0 - f);
  return t;
}

CloudDiffusionInput diffusion_input(const CloudMedium& m, const IncidentRadiance& incident, const CloudBakeSettings& s) {
  const CloudMedium t = transport_medium(m, s);
  CloudDiffusionInput in;
  in.size = t.size;
  in.spacing = {t.spacing_m.x, t.spacing_m.y, t.spacing_m.z};
  in.extinction = t.extinction;
  in.albedo = t.albedo;
  in.g = t.g;
  in.q0 = incident.q0;
  in.q1 = incident.q1;
  const double keep = s.delta_eddington && m.g > 0.0 ? 1.0 - m.albedo * m.g * m.g : 1.0;
  in.empty_extinction = keep * s.empty_optical_depth / std::min({m.spacing_m.x, m.spacing_m.y, m.spacing_m.z});
  in.marshak_A = s.marshak_A;
  return in;
}

Result<CloudBake> bake_cloud(const CloudMedium& m, const CloudLighting& l, const CloudBakeSettings& s, jobs::JobSystem* jobs) {
  BRUME_TRY(validate(s));
  const auto t0 = std::chrono::steady_clock::now();
  const jobs::ParallelFor parallel = jobs ? jobs::ParallelFor(*jobs) : jobs::ParallelFor();
  IncidentRadianceSettings incident_settings = s.incident;
  incident_settings.progress = nullptr;
  if (s.progress) incident_settings.progress = [&s](double f) { s.progress("incident", f); };
  auto incident = compute_incident_radiance(transport_medium(m, s), l, incident_settings, parallel);
  if (!incident.ok()) return incident.error();
  const double incident_ms = ms_since(t0);
  const IncidentRadiance direct = s.clear_air_iterations > 0 ? incident.value() : IncidentRadiance{};
  auto bake = bake_cloud_from_incident(m, std::move(incident.value()), s, jobs);
  if (!bake.ok()) return bake;
  bake->timings.incident_ms = incident_ms;
  if (s.clear_air_iterations == 0) return bake;
  return iterate_clear_air(m, l, direct, std::move(*bake), s, jobs);
}

Result<CloudBake> bake_cloud_from_incident(const CloudMedium& m, IncidentRadiance incident, const CloudBakeSettings& s,
                                           jobs::JobSystem* jobs) {
  BRUME_TRY(validate(s));
  BRUME_TRY(validate(m));
  const std::size_t n = m.voxel_count();
  if (incident.q0.size() != n || incident.q1.size() != n || incident.sun_transmittance.size() != n ||
      incident.sky_mean.size() != n || incident.sky_flux.size() != n)
    return make_error(code(CloudsErrc::invalid_settings), "cloud bake: the incident radiance has {} voxels, the medium {}",
                      incident.q0.size(), n);
  CloudBake bake;
  bake.incident = std::move(incident);
  auto t0 = std::chrono::steady_clock::now();
  const CloudDiffusionInput in = diffusion_input(m, bake.incident, s);
  BRUME_TRY(validate(in));
  bake.dense.assign(m.voxel_count(), 0);
  bool any = false;  // a dense voxel with a source: else I0 = 0 (and the relative residual is 0 / 0)
  for (std::size_t i = 0; i < m.voxel_count(); ++i) {
    bake.dense[i] = static_cast<double>(in.extinction[i]) > in.empty_extinction ? 1 : 0;
    const bool lit = in.q0[i] != 0.0f || in.q1[i] != glm::vec3(0.0f);
    any = any || (bake.dense[i] && lit);
  }
  bake.i0.assign(m.voxel_count(), 0.0f);
  bake.flux.assign(m.voxel_count(), glm::vec3(0.0f));
  if (!any) {
    if (s.progress) s.progress("solve", 1.0);
    return bake;
  }
  const DiffusionSystem system = assemble_cloud_diffusion(in);
  bake.timings.assemble_ms = ms_since(t0);

  t0 = std::chrono::steady_clock::now();
  if (s.progress) s.progress("solve", 0.0);
  auto solved = solve_diffusion(system, s.solver, jobs);
  if (!solved.ok()) return solved.error();
  bake.timings.solve_ms = ms_since(t0);
  bake.cycles = solved->iterations;
  bake.residual_history = solved->residual_history;
  if (!solved->converged)
    return make_error(code(CloudsErrc::invalid_settings),
                      "cloud bake: the diffusion solve stopped at residual {} after {} iterations (tolerance {})",
                      solved->residual(), solved->iterations, s.solver.solve.tolerance);
  for (std::size_t i = 0; i < m.voxel_count(); ++i) bake.i0[i] = bake.dense[i] ? static_cast<float>(solved->phi[i]) : 0.0f;
  bake.flux = diffuse_flux(m, in, solved->phi, bake.dense);
  if (s.progress) s.progress("solve", 1.0);
  return bake;
}

}  // namespace brume::clouds

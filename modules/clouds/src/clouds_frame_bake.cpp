// bake_cloud_frame: one incident walk for the three channels, then one diffusion solve per channel.
#include "brume/clouds/clouds_frame_bake.hpp"

#include <chrono>

#include "brume/clouds/cloud_clear_air.hpp"
#include "brume/clouds/incident_radiance.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"

namespace brume::clouds {

namespace {

// The incident walk is ~90% of a bake (modules/clouds/README.md): it gets that share of the bar.
constexpr double kIncidentShare = 0.85;
// With clear-air iterations the border voxels' viewing cubes dominate instead, and the solves
// take kSolveShareClearAir of what the walk leaves.
constexpr double kIncidentShareClearAir = 0.3;
constexpr double kSolveShareClearAir = 0.1;

}  // namespace

GatherFields CloudsFrameBake::fields() const {
  GatherFields f;
  f.medium = &medium;
  f.sun_travel = lighting[0].sun_travel;
  f.sun_transmittance = channels[0].incident.sun_transmittance;
  f.dense = channels[0].dense;
  for (std::size_t c = 0; c < 3; ++c) {
    const CloudBake& b = channels[c];
    f.channels[c] = {lighting[c].sun_irradiance, b.i0, b.flux, b.incident.sky_mean, b.incident.sky_flux};
  }
  f.channel_count = 3;
  return f;
}

std::vector<float> CloudsFrameBake::texels() const {
  const std::size_t n = medium.voxel_count();
  std::vector<float> t(n * kFrameTexelFloats, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    float* v = &t[i * kFrameTexelFloats];
    v[0] = medium.extinction[i];
    v[1] = channels[0].incident.sun_transmittance[i];
    v[2] = channels[0].dense[i] ? 1.0f : 0.0f;
    for (std::size_t c = 0; c < 3; ++c) {
      v[4 + c] = channels[c].i0[i];
      v[8 + 4 * c] = channels[c].incident.sky_mean[i];
      const glm::vec3 r1 = channels[c].incident.sky_flux[i];
      v[9 + 4 * c] = r1.x;
      v[10 + 4 * c] = r1.y;
      v[11 + 4 * c] = r1.z;
    }
  }
  return t;
}

Result<CloudsFrameBake> bake_cloud_frame(const CloudMedium& m, const std::array<CloudLighting, 3>& lighting,
                                         const CloudBakeSettings& s, jobs::JobSystem* jobs,
                                         const CloudsBakeProgress& progress) {
  BRUME_TRY(validate(s));
  BRUME_TRY(validate(m));
  const auto start = std::chrono::steady_clock::now();
  const auto ms_since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  const jobs::ParallelFor parallel = jobs ? jobs::ParallelFor(*jobs) : jobs::ParallelFor();
  const bool clear_air = s.clear_air_iterations > 0;
  const double incident_share = clear_air ? kIncidentShareClearAir : kIncidentShare;
  const double solve_share = clear_air ? kSolveShareClearAir : 1.0;
  // After the walk: the three solves share solve_share of the rest, channel after channel, then
  // the joint clear-air iterations the remainder.
  const auto after_walk = [incident_share](double within) { return incident_share + (1.0 - incident_share) * within; };
  IncidentRadianceSettings incident_settings = s.incident;
  incident_settings.progress = nullptr;
  if (progress) incident_settings.progress = [&progress, incident_share](double f) { progress("incident", incident_share * f); };
  auto incident = compute_incident_radiance_channels(transport_medium(m, s), lighting, incident_settings, parallel);
  if (!incident.ok()) return incident.error();
  CloudsFrameBake out;
  out.report.incident_ms = ms_since(start);
  out.medium = m;
  out.lighting = lighting;
  out.report.size = m.size;
  out.report.clear_air_iterations = s.clear_air_iterations;
  std::vector<CloudBake> bakes;
  std::vector<IncidentRadiance> direct;
  for (std::size_t c = 0; c < 3; ++c) {
    CloudBakeSettings channel_settings = s;
    channel_settings.progress = nullptr;
    if (progress) {
      channel_settings.progress = [&progress, &after_walk, c, solve_share](std::string_view, double f) {
        progress("solve", after_walk(solve_share * (static_cast<double>(c) + f) / 3.0));
      };
    }
    if (clear_air) direct.push_back((*incident)[c]);
    auto bake = bake_cloud_from_incident(m, std::move((*incident)[c]), channel_settings, jobs);
    if (!bake.ok()) return bake.error();
    bakes.push_back(std::move(*bake));
  }
  if (clear_air) {
    // One set of viewing cubes per iteration serves all three channels.
    CloudBakeSettings iteration_settings = s;
    iteration_settings.progress = nullptr;
    const auto on_iteration = [&](std::uint32_t it, std::uint32_t count) {
      if (progress) progress("clear-air", after_walk(solve_share + (1.0 - solve_share) * it / static_cast<double>(count)));
    };
    auto iterated = iterate_clear_air_channels(m, lighting, direct, std::move(bakes), iteration_settings, jobs, on_iteration);
    if (!iterated.ok()) return iterated.error();
    bakes = std::move(*iterated);
    out.report.clear_air_ms = bakes[0].timings.clear_air_ms;
    out.report.border_voxels = bakes[0].border_voxels;
  }
  for (std::size_t c = 0; c < 3; ++c) {
    CloudBake& bake = bakes[c];
    if (clear_air) out.report.clear_air_cycles[c] = bake.clear_air_cycles;
    out.report.assemble_ms += bake.timings.assemble_ms;
    out.report.solve_ms += bake.timings.solve_ms;
    out.report.cycles[c] = bake.cycles;
    out.report.residual[c] = bake.residual_history.empty() ? 0.0 : bake.residual_history.back();
    out.report.residual_history[c] = bake.residual_history;
    out.channels[c] = std::move(bake);
  }
  out.report.total_ms = ms_since(start);
  if (progress) progress("solve", 1.0);
  return out;
}

}  // namespace brume::clouds

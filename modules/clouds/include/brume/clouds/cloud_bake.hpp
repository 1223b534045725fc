// The cloud bake (Max et al. 2004, steps 2-3): reduced incident radiance, then the diffusion
// solve for I0 with those sources, and the diffuse flux for the gather. One colour channel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_diffusion.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"
#include "brume/clouds/diffusion_solver.hpp"
#include "brume/clouds/incident_radiance.hpp"

namespace brume::jobs {
class JobSystem;
}

namespace brume::clouds {

struct CloudBakeSettings {
  IncidentRadianceSettings incident{};
  // Voxels thinner than this optical depth across their smallest edge are clear air for the
  // diffusion solve: the diffusion approximation needs many scatterings per voxel (the paper's
  // density threshold T), and without it D spans decades across soft fringes and multigrid
  // degrades (README, "The cloudscape solve").
  double empty_optical_depth = 0.1;
  // The Marshak condition's A in I0 + 2 A D dI0/dn = 0 (1: no diffuse light enters the cloud).
  double marshak_A = 1.0;
  // Clear-air iterations (cloud_clear_air.hpp): 0, 1 or 2 re-solves with the cloud's light fed
  // back across clear air; each renders a viewing cube of clear_air_cube_subcells^2 rays per bin
  // at every border voxel (costly on big clouds: off by default).
  std::uint32_t clear_air_iterations = 0;
  int clear_air_cube_subcells = 2;
  // delta-Eddington scaling of the forward peak (f = g^2 of the HG phase counted as unscattered;
  // f = 0 for g <= 0): the incident walk and the diffusion see kappa (1 - a f), albedo
  // a (1 - f) / (1 - a f) and g' = (g - f) / (1 - f) = g / (1 + g) (transport_medium). sigma_tr = kappa (1 - a g) and sigma_a = kappa (1 - a) are
  // unchanged by it; what changes is how deep the first-scattered source lies: with g = 0.85 the
  // light scattered into the peak travels on as if unscattered, which the plain P1 source puts at the
  // lit face. The gather needs no change: its sun and sky transmittance are then the scaled ones,
  // so its single scattering also carries the light that scattered only into the peak.
  // Off: measured against the Monte Carlo ground truth it darkens the small cumulus from -15.7% to
  // -32.4% (README, "Where the light is lost").
  bool delta_eddington = false;
  DiffusionSolverSettings solver = default_solver();
  // Called on the calling thread as the bake advances: ("incident", fraction of directions walked),
  // then ("solve", 0) once the system is assembled and ("solve", 1) when I0 and J are done. The
  // fraction never decreases within a stage. Empty: none. (incident.progress is replaced.)
  std::function<void(std::string_view stage, double fraction)> progress;

  static DiffusionSolverSettings default_solver() {
    DiffusionSolverSettings s;
    s.solve.tolerance = 1e-8;
    s.solve.max_iterations = 100;
    return s;
  }
};

struct CloudBakeTimings {
  double incident_ms = 0.0;
  double assemble_ms = 0.0;
  double solve_ms = 0.0;
  double clear_air_ms = 0.0;  // the viewing cubes and the re-solves of the clear-air iterations
};

struct CloudBake {
  IncidentRadiance incident;
  std::vector<float> i0;            // diffuse radiance, sphere average, per voxel (0 in clear air)
  std::vector<glm::vec3> flux;      // J = I1 / 3 = -D grad I0 + 3 D Q1 per voxel (0 in clear air)
  std::vector<std::uint8_t> dense;  // 1 where the voxel is a diffusion unknown
  std::uint32_t cycles = 0;
  std::vector<double> residual_history;
  CloudBakeTimings timings;
  std::vector<std::uint32_t> clear_air_cycles;  // cycles of each clear-air re-solve (the last is `cycles`)
  std::size_t border_voxels = 0;                // clear-air border voxels (0 without the iterations)
};

// Errors: the settings (empty_optical_depth finite and >= 0, clear_air_iterations <= 2,
// clear_air_cube_subcells 1..16, named) and every validate() below;
// a solve that does not reach its tolerance is an error naming the residual.
[[nodiscard]] Status validate(const CloudBakeSettings& s);

// The medium light is transported through in the bake: m itself, or its delta-Eddington scaling
// (delta_eddington above). Voxel layout and spacing are m's.
[[nodiscard]] CloudMedium transport_medium(const CloudMedium& m, const CloudBakeSettings& s);

// The diffusion problem of a medium and its sources: kappa, albedo, g, Q0, Q1 per voxel, the
// clear-air threshold as empty_extinction; m is the cloud's own medium (the transport scaling is
// applied here, the threshold scaled with kappa so the same voxels are dense).
[[nodiscard]] CloudDiffusionInput diffusion_input(const CloudMedium& m, const IncidentRadiance& incident,
                                                  const CloudBakeSettings& s);

// jobs may be null (serial). Bit-identical for every thread count.
[[nodiscard]] Result<CloudBake> bake_cloud(const CloudMedium& m, const CloudLighting& l, const CloudBakeSettings& s,
                                           jobs::JobSystem* jobs = nullptr);

// The bake from an incident radiance already computed (compute_incident_radiance_channels shares
// one walk between colour channels) through transport_medium(m, s); its timings report no incident time.
[[nodiscard]] Result<CloudBake> bake_cloud_from_incident(const CloudMedium& m, IncidentRadiance incident,
                                                         const CloudBakeSettings& s, jobs::JobSystem* jobs = nullptr);

}  // namespace brume::clouds

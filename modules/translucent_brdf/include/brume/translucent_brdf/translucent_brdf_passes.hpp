// The translucent-BRDF passes' uniform block (the std140 mirror every pass and CPU kernel reads) and how it is filled.
//
// One block serves the four passes of a frame: the per-material dipole coefficients are derived
// once here (double, rounded to float), so the GLSL and the CPU kernels read the same numbers and
// neither re-derives them. Lengths in metres, coefficients in 1/m.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>

#include "brume/base/error.hpp"
#include "brume/scene/translucent_material.hpp"
#include "translucent_brdf_constants.h"

namespace brume::translucent_brdf {

// Mirror of TranslucentBrdfBlock in translucent_brdf_common.glsl.
struct TranslucentBrdfBlock {
  glm::ivec4 info{0};   // x material count, y samples per channel, z debug view (BRUME_TBRDF_VIEW_*), w gather mode
  glm::ivec4 flags{0};  // x LpvVolume boxes, y 1 = ShadowMaps bound, z 1 = sky present, w naive radius (px)
  glm::vec4 lambda{1.0f, 1.0f, 1.0f, 0.0f};     // lambda1 (Phong), lambda2 (subsurface), lambda3 (compensation)
  glm::vec4 lambda_sm{1.0f, 1.0f, 0.0f, 0.0f};  // lambda_s (single), lambda_m (multiple)
  glm::vec4 sky_zenith{0.0f};                   // rgb W/(m^2 sr)
  glm::vec4 sky_horizon{0.0f};
  glm::ivec4 box{0};  // x 1 = the cube light box (box_radiance) stands for the sky's closed form
  glm::vec4 box_radiance[BRUME_TBRDF_CUBE_FACES]{};  // rgb W/(m^2 sr) of face f (cube_light_box.hpp)
  glm::vec4 lpv_min[BRUME_TBRDF_MAX_LPV_VOLUMES]{};  // world box corners (m)
  glm::vec4 lpv_max[BRUME_TBRDF_MAX_LPV_VOLUMES]{};
  glm::vec4 sigma_a_eta[BRUME_TBRDF_MAX_MATERIALS]{};   // sigma_a rgb, w = eta
  glm::vec4 sigma_s_g[BRUME_TBRDF_MAX_MATERIALS]{};     // sigma_s = sigma_s' / (1 - g) rgb, w = g
  glm::vec4 sigma_tr_fdr[BRUME_TBRDF_MAX_MATERIALS]{};  // sigma_tr rgb, w = Fdr
  glm::vec4 zr[BRUME_TBRDF_MAX_MATERIALS]{};            // 1 / sigma_t' rgb
  glm::vec4 zv[BRUME_TBRDF_MAX_MATERIALS]{};            // zr (1 + 4A/3) rgb
  glm::vec4 alpha_prime[BRUME_TBRDF_MAX_MATERIALS]{};   // sigma_s' / sigma_t' rgb
  glm::vec4 rd_total[BRUME_TBRDF_MAX_MATERIALS]{};      // dipole_rd_total rgb
  // Row m: the radii (m) of sample k per channel, u = (k + 0.5) / samples through dipole_sample_radius.
  glm::vec4 radii[BRUME_TBRDF_MAX_MATERIALS * BRUME_TBRDF_MAX_SAMPLES]{};
};
static_assert(sizeof(TranslucentBrdfBlock) ==
                  16 * (7 + BRUME_TBRDF_CUBE_FACES + 2 * BRUME_TBRDF_MAX_LPV_VOLUMES + 7 * BRUME_TBRDF_MAX_MATERIALS +
                        BRUME_TBRDF_MAX_MATERIALS * BRUME_TBRDF_MAX_SAMPLES),
              "TranslucentBrdfBlock must match std140 TranslucentBrdfBlock in translucent_brdf_common.glsl");

// Writes material `index` of `block` (its coefficients and its row of `samples` radii). Errors name
// the material and the parameter (validate(TranslucentMaterial), a channel with sigma_s' + sigma_a = 0,
// index or samples out of range).
[[nodiscard]] Status set_block_material(TranslucentBrdfBlock& block, int index, const scene::TranslucentMaterial& m,
                                        int samples);

}  // namespace brume::translucent_brdf

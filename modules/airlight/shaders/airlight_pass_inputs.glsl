// What the airlight deferred passes (airlight-resolve, airlight-raymarch) read besides the G-buffer:
// the H/J tables at the module's texture slots and the pass block, mirrored in C++ by
// airlight::AirlightPassBlock (airlight_module.cpp, size pinned by a static_assert).
#include "shader_bindings.h"

layout(binding = BRUME_TEX_MODULE_FIRST + 0) uniform sampler2D t_h_lo;  // G_0..3 (exact mode: HG, isotropic)
layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler2D t_h_hi;  // G_4..7
layout(binding = BRUME_TEX_MODULE_FIRST + 2) uniform sampler3D t_j_lo;
layout(binding = BRUME_TEX_MODULE_FIRST + 3) uniform sampler3D t_j_hi;

layout(std140, binding = BRUME_UBO_PASS) uniform AirlightBlock {
  vec4 u_kt;      // rgb: extinction per channel (1/m); w: 1 when all three are equal
  vec4 u_w_lo;    // (2k+1) g^k, k = 0..3 (exact mode: 1, 0, 0, 0)
  vec4 u_w_hi;    // k = 4..7
  vec4 u_params;  // x: g, y: 1 in exact mode, z: ray-march samples per ray, w: 1 = La only (debug view)
  vec4 u_albedo;  // rgb: sigma_s / kappa_t (scattered light scales with it, attenuation does not); w: 0 = leave shadowed point lights out of La
  vec4 u_cull;    // x: p_max pi / cutoff, the in-scatter cull radius scale (airlight_inscatter_cull.glsl); < 0: every point light, no tile list
};

#version 450 core
// translucent-brdf-compose: Eq. 4 on this module's pixels,
//   Lo = lambda1 L_core + lambda2 (lambda_s Lss + lambda_m Lsm) + lambda3 Lcr,
// L_core the core's scene-lighting radiance (Ls + Ld + La with shadows, and emission); every other
// pixel (opaque, sky, SSLPV's translucent ones) passes SceneColor through. Debug views show one
// term unweighted on this module's pixels (irradiance: E_t / pi; thickness: d in cm). A frame
// without the transmission pass (lambda3 = 0) binds the irradiance at Lcr's slot and never reads it.
// CPU twin: compose_kernel (translucent_brdf_kernels.cpp).
#include "translucent_brdf_common.glsl"

layout(binding = BRUME_TEX_SCENE_COLOR) uniform sampler2D t_scene_color;
layout(binding = BRUME_TEX_MODULE_FIRST) uniform sampler2D t_irradiance;
layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler2D t_lss;
layout(binding = BRUME_TEX_MODULE_FIRST + 2) uniform sampler2D t_lsm;
layout(binding = BRUME_TEX_MODULE_FIRST + 3) uniform sampler2D t_lcr;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 core = texture(t_scene_color, v_uv);
  vec4 n4 = texture(t_normal, v_uv);
  int m = tbrdf_material(n4.w);
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  if (m < 0 || !tbrdf_owned(p)) {
    o_color = core;
    return;
  }
  vec3 lss = texture(t_lss, v_uv).rgb;
  vec3 lsm = texture(t_lsm, v_uv).rgb;
  vec3 c;
  int view = u_info.z;
  if (view == BRUME_TBRDF_VIEW_PHONG) c = core.rgb;
  else if (view == BRUME_TBRDF_VIEW_SINGLE) c = lss;
  else if (view == BRUME_TBRDF_VIEW_MULTIPLE) c = lsm;
  else if (view == BRUME_TBRDF_VIEW_IRRADIANCE) c = texture(t_irradiance, v_uv).rgb / kTbrdfPi;
  else if (view == BRUME_TBRDF_VIEW_TRANSMISSION) c = texture(t_lcr, v_uv).rgb;
  else if (view == BRUME_TBRDF_VIEW_THICKNESS) c = vec3(texture(t_lcr, v_uv).a * BRUME_TBRDF_THICKNESS_VIEW_PER_M);
  else {
    c = u_lambda.x * core.rgb + u_lambda.y * (u_lambda_sm.x * lss + u_lambda_sm.y * lsm);
    if (u_lambda.z > 0.0) c += u_lambda.z * texture(t_lcr, v_uv).rgb;
  }
  o_color = vec4(c, core.a);
}

#version 450 core
// translucent-brdf-single: Lss from the BRDF result (Wang et al. Eq. 7, gathered as Eq. 9 over the
// multiple-scattering pass's samples, "the same sampling"):
//   Lss_c = sum_lights (1/N) sum_k 2 sigma_s alpha e^{-sigma_tc s_k} L_BRDF,c,
// L_BRDF the light's Phong radiance at x_o (kd cos + ks cos_r^n, times its shadowed irradiance),
// s_k the length along the refracted eye path to where the refracted light path entering at the
// neighbour x_k meets it (closest approach when skew), sigma_tc = sigma_t (1 + |N.wo'| / |N.wi'|),
// alpha = sigma_s / sigma_t. sigma_s in 2 sigma_s alpha is in 1/mm, the unit of the paper's Table 1
// (BRUME_TBRDF_LSS_LENGTH_M), for which Eq. 7 was fitted; (N.H)^tau of Eq. 9 with tau = 0. With the
// cube light box on, its six faces are lights here too.
// CPU twin: single_kernel (translucent_brdf_kernels.cpp).
#include "translucent_brdf_common.glsl"

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_lss;

// One light's contribution; l and l_brdf from tbrdf_light_irradiance and the Phong lobe at x_o.
vec3 tbrdf_lss_light(int m, vec3 p, vec3 n, vec3 to_eye, vec3 l, vec3 l_brdf, vec3 t, vec3 b) {
  float eta = u_sigma_a_eta[m].w;
  vec3 wo = tbrdf_refract_inward(to_eye, n, eta);
  vec3 wi = tbrdf_refract_inward(l, n, eta);
  float cos_ratio = abs(dot(n, wo)) / max(abs(dot(n, wi)), 1e-6);
  float bb = dot(wo, wi);
  float denom = 1.0 - bb * bb;
  vec3 sigma_s = u_sigma_s_g[m].rgb;
  vec3 sigma_t = sigma_s + u_sigma_a_eta[m].rgb;
  vec3 gain = 2.0 * (sigma_s * BRUME_TBRDF_LSS_LENGTH_M) * (sigma_s / sigma_t);
  int samples = u_info.y;
  vec3 sum = vec3(0.0);
  for (int c = 0; c < 3; ++c) {
    float sigma_tc = sigma_t[c] * (1.0 + cos_ratio);
    float reject_base = u_zr[m][c];
    for (int k = 0; k < samples; ++k) {
      float r = u_radii[m * BRUME_TBRDF_MAX_SAMPLES + k][c];
      float a = float(k) * BRUME_TBRDF_GOLDEN_ANGLE;
      vec3 q = p + r * (cos(a) * t + sin(a) * b);
      vec2 uv;
      vec3 x;
      if (!tbrdf_neighbour(q, n, m, BRUME_TBRDF_DEPTH_REJECT * (r + reject_base), uv, x)) continue;
      vec3 w0 = p - x;
      float dd = dot(wo, w0), ee = dot(wi, w0);
      float s = max(denom > 1e-12 ? (bb * ee - dd) / denom : -dd, 0.0);
      sum[c] += s > 0.0 ? exp(-sigma_tc * s) : 1.0;
    }
  }
  return gain * l_brdf * sum / float(samples);
}

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  int m = tbrdf_material(n4.w);
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  if (m < 0 || !tbrdf_owned(p)) {
    o_lss = vec4(0.0);
    return;
  }
  vec3 n = normalize(n4.xyz);
  vec3 kd = texture(t_albedo, v_uv).rgb;
  vec4 ks_n = texture(t_specular, v_uv);
  vec3 to_eye = normalize(u_camera_pos.xyz - p);
  vec3 r = reflect(-to_eye, n);
  vec3 t, b;
  tbrdf_tangents(n, t, b);
  vec3 lss = vec3(0.0);
  uint tile = brume_light_tile(gl_FragCoord.xy);
  uint count = brume_tile_light_count(tile);
  for (uint k = 0u; k < count; ++k) {
    vec3 l;
    vec3 el = tbrdf_light_irradiance(u_lights[brume_tile_light(tile, k)], p, n, l);
    float cos_s = dot(n, l);
    if (cos_s <= 0.0) continue;
    vec3 l_brdf = el * (kd * cos_s + ks_n.rgb * pow(max(dot(r, l), 0.0), max(ks_n.a, 1.0)));
    lss += tbrdf_lss_light(m, p, n, to_eye, l, l_brdf, t, b);
  }
  for (int i = brume_first_directional(); i < u_light_counts.x; ++i) {
    vec3 l;
    vec3 el = tbrdf_light_irradiance(u_lights[i], p, n, l);
    float cos_s = dot(n, l);
    if (cos_s <= 0.0) continue;
    vec3 l_brdf = el * (kd * cos_s + ks_n.rgb * pow(max(dot(r, l), 0.0), max(ks_n.a, 1.0)));
    lss += tbrdf_lss_light(m, p, n, to_eye, l, l_brdf, t, b);
  }
  // The paper's single scattering under the cube light box: each face as the directional light of
  // its vector irradiance (tbrdf_cube_face_vector).
  if (u_flags.z != 0 && u_box.x != 0) {
    for (int f = 0; f < BRUME_TBRDF_CUBE_FACES; ++f) {
      vec3 fv = tbrdf_cube_face_vector(f, n);
      float len = length(fv);
      if (len <= 1e-7) continue;
      vec3 l = fv / len;
      float cos_s = dot(n, l);
      if (cos_s <= 0.0) continue;
      vec3 el = u_box_radiance[f].rgb * len;
      vec3 l_brdf = el * (kd * cos_s + ks_n.rgb * pow(max(dot(r, l), 0.0), max(ks_n.a, 1.0)));
      lss += tbrdf_lss_light(m, p, n, to_eye, l, l_brdf, t, b);
    }
  }
  o_lss = vec4(lss, 1.0);
}

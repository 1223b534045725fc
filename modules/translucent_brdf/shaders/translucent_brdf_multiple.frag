#version 450 core
// translucent-brdf-multiple: Lsm, Jensen's dipole gathered over image-space neighbours of the
// irradiance buffer (brdf_sss_terms.hpp's lsm_estimate):
//   Lsm_c = Ft(eta, N.V) / pi * (1/N) sum_k Rd_c(d_k) E_c(x_k) / pdf_c(r_k),
// sample k of channel c aimed at radius r_k (u = (k + 0.5) / N through dipole_sample_radius of that
// channel) and angle k times the golden angle in the tangent plane, x_k the point the G-buffer
// shows there (d_k = |x_k - x_o| rebuilt from depth), pdf_c(r) = Rd_c(r) / Rd_total_c. Neighbours of
// another material, across a crease or a depth step contribute nothing.
// The naive gather (u_info.w = BRUME_TBRDF_GATHER_NAIVE) instead sums Rd_c(d) E_c dA over every
// pixel of a square of u_flags.w pixels either side, dA the pixel's footprint on its tangent plane.
// CPU twin: multiple_kernel (translucent_brdf_kernels.cpp).
#include "translucent_brdf_common.glsl"

layout(binding = BRUME_TEX_MODULE_FIRST) uniform sampler2D t_irradiance;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_lsm;

vec3 tbrdf_ray(vec2 uv) { return brume_world_from_depth(uv, 1.0) - u_camera_pos.xyz; }

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  int m = tbrdf_material(n4.w);
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  if (m < 0 || !tbrdf_owned(p)) {
    o_lsm = vec4(0.0);
    return;
  }
  vec3 n = normalize(n4.xyz);
  vec3 to_eye = normalize(u_camera_pos.xyz - p);
  float eta = u_sigma_a_eta[m].w;
  vec3 sum = vec3(0.0);
  if (u_info.w == BRUME_TBRDF_GATHER_NAIVE) {
    vec2 texel = 1.0 / u_viewport.xy;
    vec3 eye = u_camera_pos.xyz;
    int radius = u_flags.w;
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        vec2 uv = v_uv + vec2(float(dx), float(dy)) * texel;
        if (uv.x < 0.0 || uv.y < 0.0 || uv.x > 1.0 || uv.y > 1.0) continue;
        vec4 nk4 = texture(t_normal, uv);
        if (brume_translucent_index(nk4.w) != m) continue;
        vec3 nk = normalize(nk4.xyz);
        if (dot(nk, n) < BRUME_TBRDF_NORMAL_REJECT_COS) continue;
        vec3 x = brume_world_from_depth(uv, texture(t_depth, uv).r);
        float d = length(x - p);
        if (abs(dot(x - p, n)) > BRUME_TBRDF_DEPTH_REJECT * (d + u_zr[m].x)) continue;
        // The pixel's footprint: rays through it and its +x, +y neighbours meet its tangent plane.
        vec3 r0 = tbrdf_ray(uv);
        vec3 r1 = tbrdf_ray(uv + vec2(texel.x, 0.0));
        vec3 r2 = tbrdf_ray(uv + vec2(0.0, texel.y));
        float h = dot(nk, x - eye);
        float c0 = dot(nk, r0), c1 = dot(nk, r1), c2 = dot(nk, r2);
        if (c0 * h <= 0.0 || c1 * h <= 0.0 || c2 * h <= 0.0) continue;
        vec3 a0 = r0 * (h / c0);
        float area = length(cross(r1 * (h / c1) - a0, r2 * (h / c2) - a0));
        vec3 e = texture(t_irradiance, uv).rgb;
        for (int c = 0; c < 3; ++c) sum[c] += tbrdf_rd(m, c, d) * e[c] * area;
      }
    }
  } else {
    vec3 t, b;
    tbrdf_tangents(n, t, b);
    int samples = u_info.y;
    for (int c = 0; c < 3; ++c) {
      float rd_total = u_rd_total[m][c];
      float reject_base = u_zr[m][c];
      for (int k = 0; k < samples; ++k) {
        float r = u_radii[m * BRUME_TBRDF_MAX_SAMPLES + k][c];
        float a = float(k) * BRUME_TBRDF_GOLDEN_ANGLE;
        vec3 q = p + r * (cos(a) * t + sin(a) * b);
        vec2 uv;
        vec3 x;
        if (!tbrdf_neighbour(q, n, m, BRUME_TBRDF_DEPTH_REJECT * (r + reject_base), uv, x)) continue;
        float d = length(x - p);
        sum[c] += tbrdf_rd(m, c, d) * texture(t_irradiance, uv)[c] * (rd_total / tbrdf_rd(m, c, r));
      }
    }
    sum /= float(samples);
  }
  o_lsm = vec4(sum * (tbrdf_fresnel_t(eta, dot(n, to_eye)) / kTbrdfPi), 1.0);
}

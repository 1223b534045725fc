#version 450 core
// clouds-gather (clouds stage): SceneColor <- T_cloud SceneColor + e^{-kt s} L_cloud, the final
// gather of Max et al. (2004) per pixel: the exact voxel walk of the view ray through the cloud's
// box, stopped at the pixel's scene depth; each voxel segment in `substeps` pieces with exact
// transmittance and the source at each piece's midpoint: albedo (p_HG(sun . w) E T_s +
// max(0, R0 + 3 g R1 . w) + I0), T_s, R0, R1 trilinear between all voxel centres, I0 between dense
// ones (renormalised), by the texture unit. s is where the ray enters the box. The arithmetic of
// clouds::gather_ray (cloud_gather.cpp), in float; CPU twin: clouds_gather_kernel.
#include "render_common.glsl"
#include "gbuffer_inputs.glsl"
#include "clouds_pass_inputs.glsl"

layout(binding = BRUME_TEX_SCENE_COLOR) uniform sampler2D t_scene_color;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

const float kPi = 3.14159265358979;

float hg_phase(float g, float cos_theta) {
  float d = 1.0 + g * g - 2.0 * g * cos_theta;
  return (1.0 - g * g) / (4.0 * kPi * d * sqrt(d));
}

// The ray's interval inside the box, clipped to [0, t_max]; false if it misses (clip_to_box).
bool clip_to_box(vec3 o, vec3 d, float t_max, vec3 lo, vec3 hi, out float t0, out float t1) {
  t0 = 0.0;
  t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    float ta = (lo[a] - o[a]) / d[a];
    float tb = (hi[a] - o[a]) / d[a];
    t0 = max(t0, min(ta, tb));
    t1 = min(t1, max(ta, tb));
  }
  return t0 < t1;
}

// The source J per channel at p (without the albedo). The fields are filtered by the sampler
// (trilinear between voxel centres, clamped at the edges: gather_ray's stencil): T_s, R0 and R1
// over all voxels; I0 over the dense ones, as the filtered I0 (0 in clear air) over the filtered
// dense mask, the renormalised average.
vec3 source_at(vec3 p, bool in_dense, float phase_sun, vec3 towards_camera) {
  vec3 uvw = (p - u_origin_albedo.xyz) / (u_spacing_g.xyz * vec3(u_size_substeps.xyz));
  vec4 medium = texture(t_cloud_medium, uvw);
  vec3 J = vec3(0.0);
  float g = u_spacing_g.w;
  if (u_terms.x > 0.5) {
    vec4 sky_r = texture(t_cloud_sky_r, uvw);
    vec4 sky_g = texture(t_cloud_sky_g, uvw);
    vec4 sky_b = texture(t_cloud_sky_b, uvw);
    J += phase_sun * u_sun_irradiance.rgb * medium.y;
    J += max(vec3(0.0), vec3(sky_r.x + 3.0 * g * dot(sky_r.yzw, towards_camera),
                             sky_g.x + 3.0 * g * dot(sky_g.yzw, towards_camera),
                             sky_b.x + 3.0 * g * dot(sky_b.yzw, towards_camera)));
  }
  if (u_terms.y > 0.5 && in_dense && medium.z > 0.0) J += max(vec3(0.0), texture(t_cloud_i0, uvw).rgb / medium.z);
  return J;
}

void main() {
  vec3 eye = u_camera_pos.xyz;
  vec3 dir = brume_view_dir(v_uv);
  vec3 scene = texture(t_scene_color, v_uv).rgb;
  // Where nothing was drawn the ray runs through the whole box (the sky is behind it).
  float t_max = 1e12;
  if (texture(t_normal, v_uv).w > 0.5) t_max = length(brume_world_from_depth(v_uv, texture(t_depth, v_uv).r) - eye);
  ivec3 n = u_size_substeps.xyz;
  vec3 lo = u_origin_albedo.xyz, h = u_spacing_g.xyz;
  vec3 hi = lo + h * vec3(n);
  float t, t_end;
  if (!clip_to_box(eye, dir, t_max, lo, hi, t, t_end)) {
    o_color = vec4(scene, 1.0);
    return;
  }
  float entry_t = t;
  // The voxel walk of traverse_grid (grid_traversal.hpp).
  vec3 entry = eye + dir * (t + 1e-7 * (t_end - t));
  ivec3 cell = clamp(ivec3(floor((entry - lo) / h)), ivec3(0), n - 1);
  ivec3 stp = ivec3(sign(dir));
  vec3 t_plane;
  for (int a = 0; a < 3; ++a)
    t_plane[a] = stp[a] == 0 ? 1e30 : (lo[a] + float(cell[a] + (stp[a] > 0 ? 1 : 0)) * h[a] - eye[a]) / dir[a];
  vec3 towards_camera = -dir;
  float phase_sun = hg_phase(u_spacing_g.w, dot(u_sun_travel.xyz, towards_camera));
  int substeps = u_size_substeps.w;
  float T = 1.0;
  vec3 L = vec3(0.0);
  int max_steps = n.x + n.y + n.z + 3;
  for (int s = 0; s < max_steps; ++s) {
    int axis = 0;
    if (t_plane[1] < t_plane[axis]) axis = 1;
    if (t_plane[2] < t_plane[axis]) axis = 2;
    float t_exit = min(max(t_plane[axis], t), t_end);
    vec4 voxel = texelFetch(t_cloud_medium, cell, 0);
    float kappa = voxel.x;
    if (kappa > 0.0) {
      float dt = (t_exit - t) / float(substeps);
      float piece = exp(-kappa * dt);
      for (int k = 0; k < substeps; ++k) {
        vec3 p = eye + dir * (t + (float(k) + 0.5) * dt);
        vec3 J = source_at(p, voxel.z > 0.5, phase_sun, towards_camera);
        L += u_origin_albedo.w * J * T * (1.0 - piece);
        T *= piece;
      }
    }
    if (t_exit >= t_end) break;
    t = t_exit;
    cell[axis] += stp[axis];
    if (cell[axis] < 0 || cell[axis] >= n[axis]) break;
    t_plane[axis] = (lo[axis] + float(cell[axis] + (stp[axis] > 0 ? 1 : 0)) * h[axis] - eye[axis]) / dir[axis];
  }
  vec3 fog = mix(vec3(0.0), exp(-u_fog_kt.rgb * entry_t), greaterThan(L, vec3(0.0)));
  o_color = vec4(T * scene + fog * L, 1.0);
}

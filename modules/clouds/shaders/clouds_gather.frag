#version 450 core
// clouds-gather (clouds stage): SceneColor <- T_cloud SceneColor + e^{-kt s} L_cloud, the final
// gather of Max et al. (2004) per pixel: the exact voxel walk of the view ray through the cloud's
// box, stopped at the pixel's scene depth; each voxel segment in `substeps` pieces with exact
// transmittance and the source at each piece's midpoint: albedo (p_HG(sun . w) E T_s +
// max(0, R0 + 3 g R1 . w) + I0), T_s, R0, R1 trilinear between all voxel centres, I0 between dense
// ones (renormalised), by the texture unit. s is where the ray enters the box. The arithmetic of
// clouds::gather_ray (cloud_gather.cpp), in float; CPU twin: clouds_gather_kernel.
//
// With the low-density segments (u_low_density.x) a first walk finds the runs of thin voxels and
// their optical depth D; the march then blends, per piece, the dense solution's sky and diffusion
// terms with weight (1 - w) and the run's source with weight w (cloud_gather.hpp). The source,
// constant over a run, is applied once the run's optical-depth midpoint is known: the march sums
// w T (1 - e^{-kappa dt}) per run and multiplies at the end. The source is the cube field's
// (cloud_cube_field.hpp): per band l, e^{-D} (e^{a D g^l} - 1) times the interpolated coefficients
// against the harmonics of the view direction, plus the sun's orders 2.. exactly.
#include "render_common.glsl"
#include "gbuffer_inputs.glsl"
#include "clouds_pass_inputs.glsl"

layout(binding = BRUME_TEX_SCENE_COLOR) uniform sampler2D t_scene_color;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

const float kPi = 3.14159265358979;
// cloud_cube_field.hpp: kMaxCubeFieldBands, kMaxFrameSegments; cloud_low_density.hpp's defaults.
const int kMaxBands = 6;
const int kMaxCoefficients = (kMaxBands + 1) * (kMaxBands + 1);
const int kMaxSegments = 16;
const int kMaxOrders = 64;
const float kTailTolerance = 1e-6;

float hg_phase(float g, float cos_theta) {
  float d = 1.0 + g * g - 2.0 * g * cos_theta;
  return (1.0 - g * g) / (4.0 * kPi * d * sqrt(d));
}

// e^x - 1 without the cancellation of thin segments' small x.
float expm1_f(float x) { return abs(x) < 1e-2 ? x * (1.0 + x * (0.5 + x / 6.0)) : exp(x) - 1.0; }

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

// The voxel walk of traverse_grid (grid_traversal.hpp).
struct Walk {
  ivec3 cell;
  ivec3 stp;
  vec3 t_plane;
  float t, t_end;
  bool done;
  int steps;
};

Walk walk_begin(vec3 eye, vec3 dir, float t, float t_end) {
  Walk w;
  ivec3 n = u_size_substeps.xyz;
  vec3 lo = u_origin_albedo.xyz, h = u_spacing_g.xyz;
  vec3 entry = eye + dir * (t + 1e-7 * (t_end - t));
  w.cell = clamp(ivec3(floor((entry - lo) / h)), ivec3(0), n - 1);
  w.stp = ivec3(sign(dir));
  for (int a = 0; a < 3; ++a)
    w.t_plane[a] = w.stp[a] == 0 ? 1e30 : (lo[a] + float(w.cell[a] + (w.stp[a] > 0 ? 1 : 0)) * h[a] - eye[a]) / dir[a];
  w.t = t;
  w.t_end = t_end;
  w.done = false;
  w.steps = n.x + n.y + n.z + 3;
  return w;
}

// The walk's current voxel (cell, [t0, t1]), then one step on; false once past the last voxel.
bool walk_next(inout Walk w, vec3 eye, vec3 dir, out ivec3 cell, out float t0, out float t1) {
  if (w.done || w.steps <= 0) return false;
  --w.steps;
  int axis = 0;
  if (w.t_plane[1] < w.t_plane[axis]) axis = 1;
  if (w.t_plane[2] < w.t_plane[axis]) axis = 2;
  float t_exit = min(max(w.t_plane[axis], w.t), w.t_end);
  cell = w.cell;
  t0 = w.t;
  t1 = t_exit;
  if (t_exit >= w.t_end) {
    w.done = true;
    return true;
  }
  w.t = t_exit;
  w.cell[axis] += w.stp[axis];
  if (w.cell[axis] < 0 || w.cell[axis] >= u_size_substeps[axis]) {
    w.done = true;
    return true;
  }
  w.t_plane[axis] = (u_origin_albedo[axis] + float(w.cell[axis] + (w.stp[axis] > 0 ? 1 : 0)) * u_spacing_g[axis] - eye[axis]) /
                    dir[axis];
  return true;
}

// The low-density weight of a voxel of extinction kappa (low_density_weight of cloud_gather.cpp).
float thin_weight(float kappa) {
  if (u_low_density.x < 0.5 || kappa <= 0.0) return 0.0;
  float tau = kappa * u_low_density.w;
  if (tau <= u_low_density.y) return 1.0;
  if (u_low_density.z <= 0.0) return 0.0;
  return clamp(1.0 - (tau - u_low_density.y) / u_low_density.z, 0.0, 1.0);
}

// real_sh of cloud_cube_field.cpp: Y_k, k = l (l + 1) + m, from the polynomial parts Q_l^m of
// P_l^m and (x + i y)^m.
void real_sh(vec3 w, int bands, out float y[kMaxCoefficients]) {
  for (int k = 0; k < kMaxCoefficients; ++k) y[k] = 0.0;
  float cm = 1.0, sm = 0.0, qmm = 1.0;
  for (int m = 0; m <= bands; ++m) {
    if (m > 0) {
      float c = cm * w.x - sm * w.y;
      sm = cm * w.y + sm * w.x;
      cm = c;
      qmm *= 2.0 * float(m) - 1.0;
    }
    float q_prev = 0.0, q = qmm;
    for (int l = m; l <= bands; ++l) {
      if (l == m + 1) {
        q_prev = q;
        q = (2.0 * float(m) + 1.0) * w.z * qmm;
      } else if (l > m + 1) {
        float next = ((2.0 * float(l) - 1.0) * w.z * q - (float(l + m) - 1.0) * q_prev) / float(l - m);
        q_prev = q;
        q = next;
      }
      float ratio = 1.0;
      for (int k = l - m + 1; k <= l + m; ++k) ratio /= float(k);
      float K = sqrt((2.0 * float(l) + 1.0) / (4.0 * kPi) * ratio);
      int at = l * (l + 1);
      if (m == 0) {
        y[at] = K * q;
      } else {
        y[at + m] = 1.41421356237 * K * q * cm;
        y[at - m] = 1.41421356237 * K * q * sm;
      }
    }
  }
}

// A run's source V / (1 - e^{-D}) per channel (field_segment_source of cloud_cube_field.cpp).
vec3 segment_source(float D, vec3 centre, float y[kMaxCoefficients], vec3 towards_camera) {
  float a = u_origin_albedo.w, g = u_spacing_g.w;
  float any_event = -expm1_f(-D);
  // low_density_orders: orders until the Poisson tail is below kTailTolerance of any event.
  float q = exp(-D), tail = any_event, sun_orders = 0.0, ai = 1.0, gi = 1.0;
  float mu = clamp(dot(u_sun_travel.xyz, towards_camera), -1.0, 1.0);
  for (int i = 1; i <= kMaxOrders && tail > kTailTolerance * any_event; ++i) {
    q *= D / float(i);
    ai *= a;
    gi *= g;
    tail -= q;
    if (i >= 2) sun_orders += q * ai * hg_phase(gi, mu);
  }
  sun_orders /= any_event;
  vec3 uvw_cells = (centre - u_origin_albedo.xyz) / u_field_spacing.xyz - 0.5;
  ivec3 np = u_field_size.xyz;
  vec3 c = clamp(uvw_cells, vec3(0.0), vec3(np - 1));
  int bands = u_field_size.w;
  int nk = (bands + 1) * (bands + 1);
  float width = float(np.x * nk);
  vec3 cube = vec3(0.0);
  float gl = 1.0;
  for (int l = 0; l <= bands; ++l) {
    vec3 band = vec3(0.0);
    for (int m = -l; m <= l; ++m) {
      int k = l * (l + 1) + m;
      vec3 uvw = vec3((float(k * np.x) + c.x + 0.5) / width, (c.y + 0.5) / float(np.y), (c.z + 0.5) / float(np.z));
      band += texture(t_cloud_field, uvw).rgb * y[k];
    }
    cube += exp(-D) * expm1_f(a * D * gl) / any_event * band;
    gl *= g;
  }
  vec3 uvw_voxels = (centre - u_origin_albedo.xyz) / (u_spacing_g.xyz * vec3(u_size_substeps.xyz));
  float Ts = texture(t_cloud_medium, uvw_voxels).y;
  return max(cube, vec3(0.0)) + sun_orders * u_sun_irradiance.rgb * Ts;
}

// The sources at p (without the albedo): J_sun, the sun's exact single scattering, and J_d, what
// the low-density solution replaces (the reduced sky's single scattering and the diffusion's
// in-scattering). The fields are filtered by the sampler (trilinear between voxel centres, clamped
// at the edges: gather_ray's stencil): T_s, R0 and R1 over all voxels; I0 over the dense ones, as
// the filtered I0 (0 in clear air) over the filtered dense mask, the renormalised average.
void source_at(vec3 p, bool in_dense, float phase_sun, vec3 towards_camera, out vec3 J_sun, out vec3 J_d) {
  vec3 uvw = (p - u_origin_albedo.xyz) / (u_spacing_g.xyz * vec3(u_size_substeps.xyz));
  vec4 medium = texture(t_cloud_medium, uvw);
  J_sun = vec3(0.0);
  J_d = vec3(0.0);
  float g = u_spacing_g.w;
  if (u_terms.x > 0.5) {
    vec4 sky_r = texture(t_cloud_sky_r, uvw);
    vec4 sky_g = texture(t_cloud_sky_g, uvw);
    vec4 sky_b = texture(t_cloud_sky_b, uvw);
    J_sun = phase_sun * u_sun_irradiance.rgb * medium.y;
    J_d = max(vec3(0.0), vec3(sky_r.x + 3.0 * g * dot(sky_r.yzw, towards_camera),
                              sky_g.x + 3.0 * g * dot(sky_g.yzw, towards_camera),
                              sky_b.x + 3.0 * g * dot(sky_b.yzw, towards_camera)));
  }
  if (u_terms.y > 0.5 && in_dense && medium.z > 0.0) J_d += max(vec3(0.0), texture(t_cloud_i0, uvw).rgb / medium.z);
}

void main() {
  vec3 eye = u_camera_pos.xyz;
  vec3 dir = brume_view_dir(v_uv);
  vec3 scene = texture(t_scene_color, v_uv).rgb;
  // Where nothing was drawn the ray runs through the whole box (the sky is behind it).
  float t_max = 1e12;
  if (texture(t_normal, v_uv).w > 0.5) t_max = length(brume_world_from_depth(v_uv, texture(t_depth, v_uv).r) - eye);
  vec3 lo = u_origin_albedo.xyz;
  vec3 hi = lo + u_spacing_g.xyz * vec3(u_size_substeps.xyz);
  float t_box, t_end;
  if (!clip_to_box(eye, dir, t_max, lo, hi, t_box, t_end)) {
    o_color = vec4(scene, 1.0);
    return;
  }
  vec3 towards_camera = -dir;
  ivec3 cell;
  float t0, t1;

  // The runs of thin voxels (low_density_segments): optical depth each; zero-length visits neither
  // extend nor close a run.
  float seg_D[kMaxSegments];
  int runs = 0;
  if (u_low_density.x > 0.5) {
    bool in_run = false;
    float D = 0.0;
    Walk w = walk_begin(eye, dir, t_box, t_end);
    while (walk_next(w, eye, dir, cell, t0, t1)) {
      if (t1 <= t0) continue;
      float kappa = texelFetch(t_cloud_medium, cell, 0).x;
      if (thin_weight(kappa) > 0.0) {
        if (!in_run) D = 0.0;
        in_run = true;
        D += kappa * (t1 - t0);
      } else if (in_run) {
        if (runs < kMaxSegments) seg_D[runs] = D;
        ++runs;
        in_run = false;
      }
    }
    if (in_run) {
      if (runs < kMaxSegments) seg_D[runs] = D;
      ++runs;
    }
  }
  float seg_A[kMaxSegments];
  vec3 seg_centre[kMaxSegments];
  bool seg_found[kMaxSegments];
  for (int k = 0; k < kMaxSegments; ++k) {
    seg_A[k] = 0.0;
    seg_centre[k] = vec3(0.0);
    seg_found[k] = false;
  }

  float phase_sun = hg_phase(u_spacing_g.w, dot(u_sun_travel.xyz, towards_camera));
  int substeps = u_size_substeps.w;
  float T = 1.0;
  vec3 L = vec3(0.0);
  int run = -1;
  bool in_run = false;
  float run_tau = 0.0;
  Walk w = walk_begin(eye, dir, t_box, t_end);
  while (walk_next(w, eye, dir, cell, t0, t1)) {
    if (t1 <= t0) continue;
    vec4 voxel = texelFetch(t_cloud_medium, cell, 0);
    float kappa = voxel.x;
    float wt = runs > 0 ? thin_weight(kappa) : 0.0;
    if (wt > 0.0) {
      if (!in_run) {
        ++run;
        run_tau = 0.0;
      }
      in_run = true;
      if (run >= kMaxSegments) {
        wt = 0.0;
      } else if (!seg_found[run]) {
        // The optical-depth midpoint: where half of the run's D is behind (the end if rounding
        // never gets there).
        float d = kappa * (t1 - t0), half_D = 0.5 * seg_D[run];
        if (run_tau + d >= half_D) {
          seg_centre[run] = eye + dir * (t0 + (half_D - run_tau) / kappa);
          seg_found[run] = true;
        } else {
          seg_centre[run] = eye + dir * t1;
        }
        run_tau += d;
      }
    } else {
      in_run = false;
    }
    if (kappa <= 0.0) continue;
    float dt = (t1 - t0) / float(substeps);
    float piece = exp(-kappa * dt);
    for (int k = 0; k < substeps; ++k) {
      vec3 p = eye + dir * (t0 + (float(k) + 0.5) * dt);
      vec3 J_sun, J_d;
      source_at(p, voxel.z > 0.5, phase_sun, towards_camera, J_sun, J_d);
      L += u_origin_albedo.w * (J_sun + (1.0 - wt) * J_d) * T * (1.0 - piece);
      if (wt > 0.0) seg_A[run] += wt * T * (1.0 - piece);
      T *= piece;
    }
  }
  if (runs > 0) {
    float y[kMaxCoefficients];
    real_sh(towards_camera, u_field_size.w, y);
    for (int k = 0; k < min(runs, kMaxSegments); ++k)
      if (seg_A[k] > 0.0) L += seg_A[k] * segment_source(seg_D[k], seg_centre[k], y, towards_camera);
  }
  vec3 fog = mix(vec3(0.0), exp(-u_fog_kt.rgb * t_box), greaterThan(L, vec3(0.0)));
  o_color = vec4(T * scene + fog * L, 1.0);
}

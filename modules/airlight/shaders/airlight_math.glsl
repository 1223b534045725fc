// Analytic anisotropic airlight in GLSL (include-only): La from the H tables, Lp,a from the J tables, fallback.
//
// Mirrors airlight_tabulated.cpp / surface_radiance.cpp line for line (the CPU float path is the
// GL path's expected value). Tables are node-centred: texel i holds axis value i/(size−1).
// Legendre mode: h_lo = H_0..H_3, h_hi = H_4..H_7 (RGBA32F), weights w_lo/w_hi = (2k+1) g^k from
// the CPU (0 above the order). Exact mode: h_lo = (HG(g), isotropic) in R and G, w_lo = (1,0,0,0).
// Tables are read with texelFetch and filtered here (see airlight_bilerp).
#include "airlight_constants.h"

const float kAlPi = 3.14159265358979;
const float kAlInv4Pi = 0.0795774715459477;

// 16-point Gauss–Legendre on [−1, 1]: positive nodes and their weights (the rule is symmetric).
const float kAlGlNode[8] = float[8](0.0950125098, 0.281603551, 0.458016778, 0.617876244, 0.755404408, 0.865631202,
                                    0.944575023, 0.989400935);
const float kAlGlWeight[8] = float[8](0.18945061, 0.182603415, 0.169156519, 0.149595989, 0.124628971, 0.0951585117,
                                      0.0622535239, 0.0271524594);

struct AirlightPhaseGpu {
  bool exact;  // exact-HG table bound instead of the Legendre pair
  float g;     // HG asymmetry (both modes: the fallback evaluates the phase directly)
  vec4 w_lo;   // (2k+1) g^k, k = 0..3
  vec4 w_hi;   // k = 4..7
};

float airlight_phase(AirlightPhaseGpu ph, float mu) {
  if (ph.exact) {
    float d = 1.0 + ph.g * ph.g - 2.0 * ph.g * mu;
    return (1.0 - ph.g * ph.g) * kAlInv4Pi / (d * sqrt(d));
  }
  float p[8];
  p[0] = 1.0;
  p[1] = mu;
  for (int k = 1; k < 7; ++k) p[k + 1] = ((2.0 * float(k) + 1.0) * mu * p[k] - float(k) * p[k - 1]) / float(k + 1);
  return kAlInv4Pi * (dot(ph.w_lo, vec4(p[0], p[1], p[2], p[3])) + dot(ph.w_hi, vec4(p[4], p[5], p[6], p[7])));
}

// Row coordinate of the H tables' b axis (h_axis_s in h_table.hpp): graded toward both phase peaks.
float airlight_h_row(float b) {
  const float k = BRUME_AIRLIGHT_H_ROW_GRADING;
  float x = 2.0 * min(b, 1.0 - b);
  float y = 0.5 * x * (1.0 + k) / (1.0 + k * x);
  return b <= 0.5 ? y : 1.0 - y;
}

// Bilinear filtering done here with texelFetch, in the arithmetic of sample_h_table(): hardware
// GL_LINEAR quantises the weights (8 bits on llvmpipe and most GPUs), which measured 3e-4 relative
// on g = 0.9 Legendre sums; four fetches buy agreement with the CPU path to float rounding.
// A shader may define BRUME_AIRLIGHT_HARDWARE_FILTER before including this file to use one
// GL_LINEAR fetch instead (the deferred pass does: 4x fewer fetches for that 3e-4).
vec4 airlight_bilerp(sampler2D tex, vec2 ab, ivec2 size) {
#ifdef BRUME_AIRLIGHT_HARDWARE_FILTER
  return texture(tex, (clamp(ab, 0.0, 1.0) * vec2(size - 1) + 0.5) / vec2(size));
#endif
  vec2 p = clamp(ab, 0.0, 1.0) * vec2(size - 1);
  ivec2 i0 = min(ivec2(p), size - 2);
  vec2 f = p - vec2(i0);
  vec4 v00 = texelFetch(tex, i0, 0), v10 = texelFetch(tex, i0 + ivec2(1, 0), 0);
  vec4 v01 = texelFetch(tex, i0 + ivec2(0, 1), 0), v11 = texelFetch(tex, i0 + ivec2(1, 1), 0);
  vec4 lo = v00 + (v10 - v00) * f.x;
  vec4 hi = v01 + (v11 - v01) * f.x;
  return lo + (hi - lo) * f.y;
}

// Well-conditioned airlight (airlight_fallback in airlight_exact.cpp): light behind the viewer in
// dense fog and other cancelling table differences. h, t: closest approach and where; r = |s|.
float airlight_fallback(AirlightPhaseGpu ph, float h, float t, float r, float kt, float ray_len, float intensity) {
  float c1 = kt * h;
  float w0 = t > 0.0 ? h / (r + t) : (r - t) / h;
  bool inf_ray = ray_len < 0.0 || ray_len >= BRUME_AIRLIGHT_INF_LENGTH;
  float c1_dw = 1e30;
  // θd − θ0 from one atan2 (atan x1 − atan x0 = atan((x1 − x0)/(1 + x0 x1)), x1 − x0 = D/h exactly):
  // a short ray far from the light would lose it to cancellation otherwise.
  float dtheta = atan(h, -t);
  if (!inf_ray) {
    float dt = ray_len - t;
    float d_end = sqrt(h * h + dt * dt);
    c1_dw = kt * (d_end + ray_len - r);
    dtheta = atan(h * ray_len, h * h - t * dt);
  }
  float pre = 2.0 * intensity * kt * exp(-kt * r) / h;
  float sum = 0.0;
  bool weak_decay = c1_dw < BRUME_AIRLIGHT_FALLBACK_EXPMAP || c1 * (1.0 + w0) < BRUME_AIRLIGHT_FALLBACK_EXPSCALE;
  float abs_g = abs(ph.g);
  if (weak_decay && ph.exact && abs_g >= BRUME_AIRLIGHT_FALLBACK_PEAK_G) {
    bool back = ph.g < 0.0;
    float delta_a = 2.0 * (back ? atan(1.0, w0) : atan(w0));
    float delta_b = back ? 0.0 : kAlPi;
    if (!inf_ray) {
      float dt = ray_len - t;
      float d_end = sqrt(h * h + dt * dt);
      float back_d = dt > 0.0 ? 2.0 * atan(h, d_end + dt) : 2.0 * atan(d_end - dt, h);
      delta_b = back ? back_d : kAlPi - back_d;
    }
    if (min(delta_a, delta_b) < BRUME_AIRLIGHT_FALLBACK_PEAK_REACH) {
      // Nodes by δ = w tan z about the phase peak (fallback_float in airlight_tabulated.cpp).
      float width = (1.0 - abs_g) / sqrt(abs_g);
      float z_a = atan(delta_a / width);
      float dz = atan(width * (back ? -dtheta : dtheta), width * width + delta_a * delta_b);
      float cos_za = cos(z_a);
      float cos_xi0 = back ? sin(0.5 * delta_a) : cos(0.5 * delta_a);
      float one_m_g = 1.0 - abs_g;
      for (int i = 0; i < 16; ++i) {
        float x = i < 8 ? -kAlGlNode[7 - i] : kAlGlNode[i - 8];
        float wgt = i < 8 ? kAlGlWeight[7 - i] : kAlGlWeight[i - 8];
        float z_off = 0.5 * dz * (x + 1.0);
        float z = z_a + z_off;
        float cos_z = cos(z);
        float delta = width * sin(z) / cos_z;
        float off = 0.5 * width * sin(back ? -z_off : z_off) / (cos_z * cos_za);
        float sh = sin(0.5 * delta);
        float cos_xi = back ? sh : cos(0.5 * delta);
        float dtan = sin(off) / max(cos_xi * cos_xi0, 1e-30);
        float d = one_m_g * one_m_g + 4.0 * abs_g * sh * sh;
        float p = (1.0 - abs_g * abs_g) * kAlInv4Pi / (d * sqrt(d));
        sum += 0.5 * wgt * (0.5 * width / (cos_z * cos_z)) * exp(-c1 * dtan) * p;
      }
      return max(0.0, pre * abs(dz) * sum);
    }
  }
  if (weak_decay) {
    float xi0 = atan(w0);
    float cos_xi0 = cos(xi0);
    float dxi = 0.5 * dtheta;
    for (int i = 0; i < 16; ++i) {
      float x = i < 8 ? -kAlGlNode[7 - i] : kAlGlNode[i - 8];
      float wgt = i < 8 ? kAlGlWeight[7 - i] : kAlGlWeight[i - 8];
      float off = 0.5 * dxi * (x + 1.0);
      float cos_xi = cos(xi0 + off);
      // tan ξ − tan ξ0 without cancellation: sin(ξ − ξ0) / (cos ξ cos ξ0); cos 2ξ = 2 cos²ξ − 1.
      float dtan = sin(off) / max(cos_xi * cos_xi0, 1e-30);
      sum += 0.5 * wgt * exp(-c1 * dtan) * airlight_phase(ph, 2.0 * cos_xi * cos_xi - 1.0);
    }
    return max(0.0, pre * dxi * sum);
  }
  float mass = c1_dw > 80.0 ? 1.0 : 1.0 - exp(-c1_dw);
  for (int i = 0; i < 16; ++i) {
    float x = i < 8 ? -kAlGlNode[7 - i] : kAlGlNode[i - 8];
    float wgt = i < 8 ? kAlGlWeight[7 - i] : kAlGlWeight[i - 8];
    float s = 0.5 * (x + 1.0);
    float w = w0 - log(1.0 - s * mass) / c1;
    float mu = (1.0 - w * w) / (1.0 + w * w);  // cos(2 atan w)
    sum += 0.5 * wgt * airlight_phase(ph, mu) / (1.0 + w * w);
  }
  return max(0.0, pre * (mass / c1) * sum);
}

// La for one light (Eq. 5 / 14). ray_len < 0 (or >= BRUME_AIRLIGHT_INF_LENGTH, float inf included) means
// the ray runs to infinity.
float airlight_la(sampler2D h_lo, sampler2D h_hi, AirlightPhaseGpu ph, float dsv, float gamma, float kt,
                  float ray_len, float intensity) {
  if (!(kt > 0.0) || ray_len == 0.0 || !(intensity > 0.0)) return 0.0;
  gamma = clamp(gamma, 0.0, kAlPi);
  float h = max(dsv * sin(gamma), BRUME_AIRLIGHT_MIN_DISTANCE);
  float t = dsv * cos(gamma);
  float r = sqrt(h * h + t * t);
  float u = kt * h;
  float a = sqrt(u / (1.0 + u));  // h_axis_a in h_table.hpp
  float num0 = t > 0.0 ? h * h : r - t;
  float den0 = t > 0.0 ? h * (r + t) : h;
  float b0 = airlight_h_row(atan((1.0 + u) * num0, den0) * (2.0 / kAlPi));
  float bd = 1.0;
  if (ray_len > 0.0 && ray_len < BRUME_AIRLIGHT_INF_LENGTH) {
    float dt = ray_len - t;
    float d_end = sqrt(h * h + dt * dt);
    float numd = dt > 0.0 ? d_end + dt : h * h;
    float dend = dt > 0.0 ? h : h * (d_end - dt);
    bd = airlight_h_row(atan((1.0 + u) * numd, dend) * (2.0 / kAlPi));
  }
  ivec2 size = textureSize(h_lo, 0);
  vec4 g0_lo = airlight_bilerp(h_lo, vec2(a, b0), size);
  vec4 gd_lo = airlight_bilerp(h_lo, vec2(a, bd), size);
  float iso0 = ph.exact ? g0_lo.y : g0_lo.x;
  float isod = ph.exact ? gd_lo.y : gd_lo.x;
  float ratio = (isod - iso0) / max(isod, 1e-30);
  float exponent = -kt * t;
  if (ratio < BRUME_AIRLIGHT_CANCEL_RATIO || exponent > 80.0)
    return airlight_fallback(ph, h, t, r, kt, ray_len, intensity);
  float sum;
  if (ph.exact) {
    sum = gd_lo.x - g0_lo.x;
  } else {
    sum = dot(ph.w_lo, gd_lo - g0_lo);
    // Orders <= 3 have w_hi = 0 (a uniform branch): skip the second texture's fetches.
    if (ph.w_hi != vec4(0.0)) {
      vec4 g0_hi = airlight_bilerp(h_hi, vec2(a, b0), size);
      vec4 gd_hi = airlight_bilerp(h_hi, vec2(a, bd), size);
      sum += dot(ph.w_hi, gd_hi - g0_hi);
    }
  }
  float c0 = kt * intensity * exp(exponent) / h;
  return max(0.0, c0 / (1.0 + u) * sum);
}

// Trilinear in the arithmetic of sample_j_table(): (a, b) bilinear per layer, then along the layer.
vec4 airlight_trilerp(sampler3D tex, vec2 ab, float layer, ivec3 size) {
#ifdef BRUME_AIRLIGHT_HARDWARE_FILTER
  vec3 q = vec3(clamp(ab, 0.0, 1.0) * vec2(size.xy - 1), clamp(layer, 0.0, float(size.z - 1)));
  return texture(tex, (q + 0.5) / vec3(size));
#endif
  vec2 p = clamp(ab, 0.0, 1.0) * vec2(size.xy - 1);
  ivec2 i0 = min(ivec2(p), size.xy - 2);
  vec2 f = p - vec2(i0);
  float pl = clamp(layer, 0.0, float(size.z - 1));
  int l0 = size.z == 1 ? 0 : min(int(pl), size.z - 2);
  int l1 = size.z == 1 ? 0 : l0 + 1;
  float fl = size.z == 1 ? 0.0 : pl - float(l0);
  vec4 r[2];
  for (int k = 0; k < 2; ++k) {
    int l = k == 0 ? l0 : l1;
    vec4 v00 = texelFetch(tex, ivec3(i0, l), 0), v10 = texelFetch(tex, ivec3(i0 + ivec2(1, 0), l), 0);
    vec4 v01 = texelFetch(tex, ivec3(i0 + ivec2(0, 1), l), 0), v11 = texelFetch(tex, ivec3(i0 + ivec2(1, 1), l), 0);
    vec4 lo = v00 + (v10 - v00) * f.x;
    vec4 hi = v01 + (v11 - v01) * f.x;
    r[k] = lo + (hi - lo) * f.y;
  }
  return r[0] + (r[1] - r[0]) * fl;
}

// Lp,a per unit kd (x) and per unit ks (y), before the clamp: the J lookups are shared by every
// channel of a grey medium, whose kd and ks still differ per channel.
vec2 airlight_surface_la_terms(sampler3D j_lo, sampler3D j_hi, AirlightPhaseGpu ph, float dsp, float cos_s,
                               float cos_r, float n, float kt, float intensity) {
  if (!(kt > 0.0) || !(intensity > 0.0)) return vec2(0.0);
  float d = max(dsp, BRUME_AIRLIGHT_MIN_DISTANCE);
  float T = kt * d;
  ivec3 size = textureSize(j_lo, 0);
  float a = sqrt(min(T, BRUME_AIRLIGHT_J_MAX_T) / BRUME_AIRLIGHT_J_MAX_T);
  // b = θ/π: the tables cover surfaces facing away from the light (θ > π/2) too.
  float c_s = clamp(cos_s, -1.0, 1.0), c_r = clamp(cos_r, -1.0, 1.0);
  vec2 cd = vec2(a, acos(c_s) * (1.0 / kAlPi));
  vec2 cs = vec2(a, acos(c_r) * (1.0 / kAlPi));
  float ls = float(BRUME_AIRLIGHT_J_LAYERS_PER_OCTAVE) * log2(max(n, 1.0));
  // Layers hold (n + 1) J̃ (layer 0: n = 1, factor 2).
  float wd = 0.5;
  float ws = 1.0 / (max(n, 1.0) + 1.0);
  vec2 j;
  if (ph.exact) {
    j = vec2(airlight_trilerp(j_lo, cd, 0.0, size).x, airlight_trilerp(j_lo, cs, ls, size).x);
  } else {
    j = vec2(dot(ph.w_lo, airlight_trilerp(j_lo, cd, 0.0, size)), dot(ph.w_lo, airlight_trilerp(j_lo, cs, ls, size)));
    if (ph.w_hi != vec4(0.0))
      j += vec2(dot(ph.w_hi, airlight_trilerp(j_hi, cd, 0.0, size)), dot(ph.w_hi, airlight_trilerp(j_hi, cs, ls, size)));
  }
  // Stored scale S(T, θ) = (1 + T)(1 + T (1 − cos θ)/2) (j_table_scale in j_table.hpp).
  vec2 scale = (1.0 + T) * (1.0 + 0.5 * T * (1.0 - vec2(c_s, c_r)));
  return intensity * kt / d * exp(-T) * vec2(wd, ws) * j / scale;
}

// Lp,a for one light (Eq. 16): kd J(T, θs, 1) + ks J(T, θs', n), J = J̃ e^{−T} / S(T, θ).
float airlight_surface_la(sampler3D j_lo, sampler3D j_hi, AirlightPhaseGpu ph, float dsp, float cos_s, float cos_r,
                          float kd, float ks, float n, float kt, float intensity) {
  vec2 t = airlight_surface_la_terms(j_lo, j_hi, ph, dsp, cos_s, cos_r, n, kt, intensity);
  return max(0.0, kd * t.x + ks * t.y);
}

// Lp,d (Eq. 10).
float airlight_surface_direct(float dsp, float cos_s, float cos_r, float kd, float ks, float n, float kt,
                              float intensity) {
  float d = max(dsp, BRUME_AIRLIGHT_MIN_DISTANCE);
  return intensity * exp(-kt * d) / (d * d) * (kd * max(cos_s, 0.0) + ks * pow(max(cos_r, 0.0), n));
}

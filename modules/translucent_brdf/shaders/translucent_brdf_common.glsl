// What every translucent-brdf pass shares: the block, the pixel's material, the ownership rule, Fresnel,
// Snell, the dipole, the frame's lights, and the image-space neighbour a gather sample lands on.
// The C++ twin of each function is in src/translucent_brdf_kernel_math.hpp (same statements, float).
#include "render_common.glsl"
#include "gbuffer_inputs.glsl"
#include "lights.glsl"
#include "shadow_common.glsl"
#include "translucent_brdf_constants.h"

// Mirror: translucent_brdf::TranslucentBrdfBlock (translucent_brdf_passes.hpp).
layout(std140, binding = BRUME_UBO_PASS) uniform TranslucentBrdfBlock {
  ivec4 u_info;   // x materials, y samples per channel, z debug view, w gather mode
  ivec4 u_flags;  // x LpvVolume boxes, y ShadowMaps bound, z sky present, w naive radius (px)
  vec4 u_lambda;
  vec4 u_lambda_sm;
  vec4 u_sky_zenith;
  vec4 u_sky_horizon;
  ivec4 u_box;  // x 1 = the cube light box stands for the sky's closed form
  vec4 u_box_radiance[BRUME_TBRDF_CUBE_FACES];
  vec4 u_lpv_min[BRUME_TBRDF_MAX_LPV_VOLUMES];
  vec4 u_lpv_max[BRUME_TBRDF_MAX_LPV_VOLUMES];
  vec4 u_sigma_a_eta[BRUME_TBRDF_MAX_MATERIALS];
  vec4 u_sigma_s_g[BRUME_TBRDF_MAX_MATERIALS];
  vec4 u_sigma_tr_fdr[BRUME_TBRDF_MAX_MATERIALS];
  vec4 u_zr[BRUME_TBRDF_MAX_MATERIALS];
  vec4 u_zv[BRUME_TBRDF_MAX_MATERIALS];
  vec4 u_alpha_prime[BRUME_TBRDF_MAX_MATERIALS];
  vec4 u_rd_total[BRUME_TBRDF_MAX_MATERIALS];
  vec4 u_radii[BRUME_TBRDF_MAX_MATERIALS * BRUME_TBRDF_MAX_SAMPLES];
};

const float kTbrdfPi = 3.14159265358979;

// The pixel's translucent material, or -1 (sky, opaque, or an index the block does not hold).
int tbrdf_material(float surface_id) {
  int m = brume_translucent_index(surface_id);
  return m < u_info.x ? m : -1;
}

// A translucent point inside an LpvVolume box is SSLPV's; every other one is this module's.
bool tbrdf_owned(vec3 p) {
  for (int i = 0; i < u_flags.x; ++i)
    if (all(greaterThanEqual(p, u_lpv_min[i].xyz)) && all(lessThanEqual(p, u_lpv_max[i].xyz))) return false;
  return true;
}

// Unpolarised Fresnel transmittance from outside (index 1) into relative index eta >= 1, cos_i in [0, 1].
float tbrdf_fresnel_t(float eta, float cos_i) {
  float c = clamp(cos_i, 0.0, 1.0);
  float sin_t2 = (1.0 - c * c) / (eta * eta);
  float cos_t = sqrt(max(1.0 - sin_t2, 0.0));
  float rs = (c - eta * cos_t) / (c + eta * cos_t);
  float rp = (eta * c - cos_t) / (eta * c + cos_t);
  return 1.0 - 0.5 * (rs * rs + rp * rp);
}

// Snell: the direction inside the medium of light crossing along -w (w away from the surface, n outward).
vec3 tbrdf_refract_inward(vec3 w, vec3 n, float eta) {
  float c = dot(w, n);
  float sin_t2 = max(1.0 - c * c, 0.0) / (eta * eta);
  float cos_t = sqrt(max(1.0 - sin_t2, 0.0));
  return -(w - c * n) / eta - cos_t * n;
}

// Jensen's dipole Rd(r) (1/m^2) of channel c of material m.
float tbrdf_rd(int m, int c, float r) {
  float zr = u_zr[m][c];
  float zv = u_zv[m][c];
  float s = u_sigma_tr_fdr[m][c];
  float dr = sqrt(r * r + zr * zr);
  float dv = sqrt(r * r + zv * zv);
  float real = zr * (s * dr + 1.0) * exp(-s * dr) / (dr * dr * dr);
  float virt = zv * (s * dv + 1.0) * exp(-s * dv) / (dv * dv * dv);
  return u_alpha_prime[m][c] / (4.0 * kTbrdfPi) * (real + virt);
}

// Irradiance (per unit area normal to the light) of one light at p and the unit direction to it;
// the core's falloff, window, cone and shadow (lighting.frag).
vec3 tbrdf_light_irradiance(BrumeLight light, vec3 p, vec3 n, out vec3 l) {
  if (int(light.direction_type.w) == BRUME_LIGHT_DIRECTIONAL) {
    l = -light.direction_type.xyz;
    float e = 1.0;
    if (u_flags.y != 0) e = brume_shadow_visibility(int(light.intensity_shadow.a), p, n);
    return light.intensity_shadow.rgb * e;
  }
  float d2;
  float e = brume_light_falloff(light, p, l, d2);
  if (u_flags.y != 0) e *= brume_shadow_visibility(int(light.intensity_shadow.a), p, n);
  return light.intensity_shadow.rgb * e;
}

// lighting.frag's ambient sky irradiance on a surface of normal n.
vec3 tbrdf_sky_irradiance(vec3 n) {
  float c = clamp(n.y, -1.0, 1.0);
  float a = acos(c);
  float s = sqrt(max(1.0 - c * c, 0.0));
  return kTbrdfPi * u_sky_horizon.rgb + (u_sky_zenith.rgb - u_sky_horizon.rgb) * ((2.0 / 3.0) * ((kTbrdfPi - a) * c + s));
}

// cube_face_projected_solid_angle (cube_light_box.hpp): face f clipped to n.w >= 0, Lambert's formula.
float tbrdf_cube_face_psa(int f, vec3 n) {
  int a = f / 2;
  vec3 c = vec3(0.0), u = vec3(0.0), v = vec3(0.0);
  c[a] = f % 2 == 0 ? 1.0 : -1.0;
  u[(a + 1) % 3] = 1.0;
  v[(a + 2) % 3] = 1.0;
  vec3 quad[4] = vec3[4](c - u - v, c + u - v, c + u + v, c - u + v);
  vec3 poly[8];
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    vec3 p = quad[i], q = quad[(i + 1) % 4];
    float dp = dot(n, p), dq = dot(n, q);
    if (dp >= 0.0) poly[count++] = p;
    if ((dp >= 0.0) != (dq >= 0.0)) poly[count++] = p + (q - p) * (dp / (dp - dq));
  }
  float sum = 0.0;
  for (int i = 0; i < count; ++i) {
    vec3 p = normalize(poly[i]), q = normalize(poly[(i + 1) % count]);
    vec3 x = cross(p, q);
    float len = length(x);
    if (len <= 1e-7) continue;
    sum += acos(clamp(dot(p, q), -1.0, 1.0)) * dot(n, x / len);
  }
  return 0.5 * abs(sum);
}

// cube_face_vector (cube_light_box.hpp): face f's vector irradiance per unit radiance above the plane
// of n, oriented so dot(n, F) >= 0; the face as a directional light from F / |F| of irradiance L |F|.
vec3 tbrdf_cube_face_vector(int f, vec3 n) {
  int a = f / 2;
  vec3 c = vec3(0.0), u = vec3(0.0), v = vec3(0.0);
  c[a] = f % 2 == 0 ? 1.0 : -1.0;
  u[(a + 1) % 3] = 1.0;
  v[(a + 2) % 3] = 1.0;
  vec3 quad[4] = vec3[4](c - u - v, c + u - v, c + u + v, c - u + v);
  vec3 poly[8];
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    vec3 p = quad[i], q = quad[(i + 1) % 4];
    float dp = dot(n, p), dq = dot(n, q);
    if (dp >= 0.0) poly[count++] = p;
    if ((dp >= 0.0) != (dq >= 0.0)) poly[count++] = p + (q - p) * (dp / (dp - dq));
  }
  vec3 sum = vec3(0.0);
  for (int i = 0; i < count; ++i) {
    vec3 p = normalize(poly[i]), q = normalize(poly[(i + 1) % count]);
    vec3 x = cross(p, q);
    float len = length(x);
    if (len <= 1e-7) continue;
    sum += acos(clamp(dot(p, q), -1.0, 1.0)) * (x / len);
  }
  sum *= 0.5;
  return dot(n, sum) < 0.0 ? -sum : sum;
}

// The environment's irradiance on a plane of normal n: the cube light box's six faces, or the sky's closed form.
vec3 tbrdf_ambient_irradiance(vec3 n) {
  if (u_box.x == 0) return tbrdf_sky_irradiance(n);
  vec3 e = vec3(0.0);
  for (int f = 0; f < BRUME_TBRDF_CUBE_FACES; ++f) e += u_box_radiance[f].rgb * tbrdf_cube_face_psa(f, n);
  return e;
}

// The G-buffer texel under world point q, if it shows material m facing like n, no further than
// `reject` from q: its uv (texel centre) and the world point rebuilt from its depth and normal.
bool tbrdf_neighbour(vec3 q, vec3 n, int m, float reject, out vec2 uv, out vec3 x) {
  vec4 clip = u_view_proj * vec4(q, 1.0);
  if (clip.w <= 0.0) return false;
  vec2 s = (clip.xy / clip.w * 0.5 + 0.5) * u_viewport.xy;
  if (s.x < 0.0 || s.y < 0.0 || s.x >= u_viewport.x || s.y >= u_viewport.y) return false;
  uv = (floor(s) + 0.5) / u_viewport.xy;
  vec4 nk = texture(t_normal, uv);
  if (brume_translucent_index(nk.w) != m) return false;
  if (dot(normalize(nk.xyz), n) < BRUME_TBRDF_NORMAL_REJECT_COS) return false;
  // The point of the texel's tangent plane on the view ray through q's exact projection: on a plane
  // |x - x_o| is the aimed radius, not the distance to the texel centre (up to a pixel off).
  vec3 nx = normalize(nk.xyz);
  vec3 xc = brume_world_from_depth(uv, texture(t_depth, uv).r);
  vec3 ray = brume_world_from_depth(s / u_viewport.xy, 1.0) - u_camera_pos.xyz;
  float cr = dot(nx, ray);
  x = abs(cr) > 1e-6 * length(ray) ? u_camera_pos.xyz + ray * (dot(nx, xc - u_camera_pos.xyz) / cr) : xc;
  vec3 dq = x - q;
  return dot(dq, dq) <= reject * reject;
}

// A unit tangent frame around n.
void tbrdf_tangents(vec3 n, out vec3 t, out vec3 b) {
  vec3 a = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  t = normalize(cross(a, n));
  b = cross(n, t);
}

// The back face's world point under uv from the thickness pass's depth (front faces culled), if
// that texel holds one: the nearest back face of a translucent mesh seen through the pixel.
bool tbrdf_back_point(sampler2D back_depth, vec2 uv, out vec3 x) {
  float z = texture(back_depth, uv).r;
  x = brume_world_from_depth(uv, z);
  return z < 1.0;
}

// The back face's outward normal rebuilt from the back depth: per axis, the neighbour whose point is
// closer (a one-sided difference never spans a silhouette on the side it avoids), oriented away from
// the eye; the view direction where a whole axis has no back face.
vec3 tbrdf_back_normal(sampler2D back_depth, vec2 uv, vec3 xb) {
  vec2 texel = 1.0 / u_viewport.xy;
  vec3 away = normalize(xb - u_camera_pos.xyz);
  vec3 xp, xm, yp, ym;
  bool bxp = tbrdf_back_point(back_depth, uv + vec2(texel.x, 0.0), xp);
  bool bxm = tbrdf_back_point(back_depth, uv - vec2(texel.x, 0.0), xm);
  bool byp = tbrdf_back_point(back_depth, uv + vec2(0.0, texel.y), yp);
  bool bym = tbrdf_back_point(back_depth, uv - vec2(0.0, texel.y), ym);
  if (!(bxp || bxm) || !(byp || bym)) return away;
  vec3 dx = bxp && (!bxm || length(xp - xb) <= length(xb - xm)) ? xp - xb : xb - xm;
  vec3 dy = byp && (!bym || length(yp - xb) <= length(xb - ym)) ? yp - xb : xb - ym;
  vec3 c = cross(dx, dy);
  float len = length(c);
  if (!(len > 0.0)) return away;
  vec3 nb = c / len;
  return dot(nb, away) < 0.0 ? -nb : nb;
}

// lcr_term (brdf_sss_terms.hpp) per channel: Ft(eta, cos_back) Ft(eta, cos_o) e^{-sigma_t' d} E_back / pi,
// sigma_t' = 1 / zr.
vec3 tbrdf_lcr(int m, float cos_o, float cos_back, float d, vec3 e_back) {
  float eta = u_sigma_a_eta[m].w;
  vec3 atten = exp(-d / u_zr[m].rgb);
  return (tbrdf_fresnel_t(eta, cos_back) * tbrdf_fresnel_t(eta, cos_o) / kTbrdfPi) * atten * e_back;
}

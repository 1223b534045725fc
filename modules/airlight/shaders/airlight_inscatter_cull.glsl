// Which point lights a view ray's in-scatter may leave out (the bound and its derivation:
// modules/airlight/include/brume/airlight/inscatter_cull.hpp, whose C++ functions are these in the
// same float order). Include-only.

// rho_cut = max_c albedo_c kt_c I_c e^{-kt_c dsv} * scale, scale = p_max pi / cutoff.
float airlight_inscatter_cull_radius(vec3 intensity, float dsv, vec3 kt, vec3 albedo, float scale) {
  float b = 0.0;
  for (int c = 0; c < 3; ++c) b = max(b, albedo[c] * kt[c] * intensity[c] * exp(-kt[c] * dsv));
  return b * scale;
}

// Distance from s (relative to the eye) to the segment eye + t dir, t in [0, d_vp] (d_vp < 0: infinite).
float airlight_ray_segment_distance(vec3 s, vec3 dir, float d_vp) {
  float t = max(dot(s, dir), 0.0);
  if (d_vp >= 0.0) t = min(t, d_vp);
  return length(s - t * dir);
}

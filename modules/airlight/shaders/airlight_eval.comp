#version 450 core
// Evaluates the airlight model on a buffer of samples: the GL path of brume-reference and the GL tests.
//
// kind 0: La per ray, sample = (dsv, γ, κt, D or −1 for ∞), (I0, −, −, −).
// kind 1: Lp,a + Lp,d per surface sample = (d_sp, cos θs, cos θs', κt), (I0, kd, ks, n).
#include "airlight_math.glsl"

layout(local_size_x = 64) in;

struct AirlightSample {
  vec4 p0;
  vec4 p1;
};
layout(std430, binding = 0) readonly buffer Samples { AirlightSample samples[]; };
layout(std430, binding = 1) writeonly buffer Results { float results[]; };

layout(binding = 0) uniform sampler2D u_h_lo;
layout(binding = 1) uniform sampler2D u_h_hi;
layout(binding = 2) uniform sampler3D u_j_lo;
layout(binding = 3) uniform sampler3D u_j_hi;
layout(location = 0) uniform int u_kind;
layout(location = 1) uniform int u_count;
layout(location = 2) uniform int u_exact;
layout(location = 3) uniform float u_g;
layout(location = 4) uniform vec4 u_w_lo;
layout(location = 5) uniform vec4 u_w_hi;

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= u_count) return;
  AirlightPhaseGpu ph = AirlightPhaseGpu(u_exact != 0, u_g, u_w_lo, u_w_hi);
  AirlightSample s = samples[i];
  float v;
  if (u_kind == 0) {
    v = airlight_la(u_h_lo, u_h_hi, ph, s.p0.x, s.p0.y, s.p0.z, s.p0.w, s.p1.x);
  } else {
    v = airlight_surface_la(u_j_lo, u_j_hi, ph, s.p0.x, s.p0.y, s.p0.z, s.p1.y, s.p1.z, s.p1.w, s.p0.w, s.p1.x) +
        airlight_surface_direct(s.p0.x, s.p0.y, s.p0.z, s.p1.y, s.p1.z, s.p1.w, s.p0.w, s.p1.x);
  }
  results[i] = v;
}

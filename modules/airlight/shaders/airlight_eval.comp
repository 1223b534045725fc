#version 450 core
// Evaluates the airlight model on a buffer of samples: the device path of brume-reference and the GL tests.
//
// kind 0: La per ray, sample = (dsv, γ, κt, D or −1 for ∞), (I0, −, −, −).
// kind 1: Lp,a + Lp,d per surface sample = (d_sp, cos θs, cos θs', κt), (I0, kd, ks, n).
// The C++ mirror of EvalBlock is airlight::AirlightEvalBlock (airlight_eval.hpp); the null device
// runs its CPU twin, airlight_eval_kernel().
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

layout(std140, binding = 0) uniform EvalBlock {
  ivec4 u_control;  // x: kind, y: sample count, z: 1 in exact mode
  vec4 u_phase;     // x: g
  vec4 u_w_lo;      // (2k+1) g^k, k = 0..3 (exact mode: 1, 0, 0, 0)
  vec4 u_w_hi;      // k = 4..7
};

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= u_control.y) return;
  AirlightPhaseGpu ph = AirlightPhaseGpu(u_control.z != 0, u_phase.x, u_w_lo, u_w_hi);
  AirlightSample s = samples[i];
  float v;
  if (u_control.x == 0) {
    v = airlight_la(u_h_lo, u_h_hi, ph, s.p0.x, s.p0.y, s.p0.z, s.p0.w, s.p1.x);
  } else {
    v = airlight_surface_la(u_j_lo, u_j_hi, ph, s.p0.x, s.p0.y, s.p0.z, s.p1.y, s.p1.z, s.p1.w, s.p0.w, s.p1.x) +
        airlight_surface_direct(s.p0.x, s.p0.y, s.p0.z, s.p1.y, s.p1.z, s.p1.w, s.p0.w, s.p1.x);
  }
  results[i] = v;
}

// Constants shared by the airlight C++ code and its GLSL (valid in both: #define only, no types, no suffixes).
#ifndef BRUME_AIRLIGHT_CONSTANTS_H
#define BRUME_AIRLIGHT_CONSTANTS_H

// Highest Legendre order the tables hold; H_0..H_7 fill two RGBA32F textures.
#define BRUME_AIRLIGHT_MAX_ORDER 7
// H table: axis a = sqrt(u/(1+u)) (u = κt·h, all of [0, ∞)), axis b = (2/π) atan((1+u) tan ξ).
// Rows are graded toward b = 0 and b = 1 (h_axis_s in h_table.hpp): 1 + k finer there, 1 + k coarser at b = ½.
// Measured worst exact-HG error of the table lookups over g ∈ [−0.95, 0.95] (brume-airlight-table-error h),
// with the bench scene's mean / p99 (brume_bench airlight/cpu calibration, g = 0.7):
//   512 rows uniform: 1.37%, 1.73e-5 / 5.15e-5;  512 rows k = 3: 0.33%, 6.4e-5 / 3.1e-4 (the middle rows
//   4x coarser cost the typical ray);  1024 rows k = 1: 0.32%, 1.0e-5 / 2.8e-5 (the default).
#define BRUME_AIRLIGHT_H_ROW_GRADING 1.0
#define BRUME_AIRLIGHT_H_SIZE_A 512
#define BRUME_AIRLIGHT_H_SIZE_B 1024
// J tables: axis a = sqrt(T / T_max) (T = κt·d_sp), axis b = θ/π (θ ∈ [0, π]), layer l ↔ Phong exponent
// n = 2^(l / LAYERS_PER_OCTAVE), so 17 layers at 2 per octave cover n = 1..256.
#define BRUME_AIRLIGHT_J_SIZE_A 64
// 96 rows over θ ∈ [0, π], by measured error (brume-airlight-table-error j SIZE_B, README "Tables"):
// worst diffuse / Phong 1.0% / 1.75% at 64 rows, 0.51% / 1.08% at 96, 0.68% / 1.05% at 128.
#define BRUME_AIRLIGHT_J_SIZE_B 96
#define BRUME_AIRLIGHT_J_LAYERS 17
// Half-octave layers: measured worst Phong error at arbitrary n 3.0% with 1 per octave, see README.
#define BRUME_AIRLIGHT_J_LAYERS_PER_OCTAVE 2
// Largest tabulated optical thickness T = κt d_sp (axis a = sqrt(T / T_max)).
#define BRUME_AIRLIGHT_J_MAX_T 32.0
// Ray lengths (metres) at or beyond this are infinite on the float paths (CPU tabulated, GLSL): a float
// cannot hold 1e300, and e^{−κt D} has underflowed there for any κt above 1e-28 /m.
#define BRUME_AIRLIGHT_INF_LENGTH 1e30
// Closest approach to a point light (metres): the frame paths' regularisation of 1/h where a ray
// passes through a light (La is low by the factor h / h_min below it); the double reference has none.
#define BRUME_AIRLIGHT_MIN_DISTANCE 0.001
// Gauss–Legendre nodes of the well-conditioned fallback (light behind the viewer in dense fog).
#define BRUME_AIRLIGHT_FALLBACK_NODES 16
// Below this ratio (G_iso(b_d) − G_iso(b_0)) / G_iso(b_d) the table difference is too cancelled: use the
// fallback. Measured worst error over 3000 random rays at 512² with a = sqrt(u/(1+u))
// (brume-airlight-table-error h): g = 0.9: 0.25 → 0.28%, 0.15 → 0.28%, 0.10 → 0.38%, 0.05 → 0.84%; g = 0:
// 0.08%, 0.10%, 0.10%, 0.10% (0.10 failed one of airlight_tabulated_test's random rays at 0.66%). 0.15 sends
// 47% of the bench scene's rays to the fallback instead of 59% (a fallback costs ~3.5 table lookups).
#define BRUME_AIRLIGHT_CANCEL_RATIO 0.15
// Fallback rule: exponential map in tan ξ when the ray's decay κt h Δtan ξ exceeds this, else uniform in ξ.
#define BRUME_AIRLIGHT_FALLBACK_EXPMAP 4.0
// ... and when the decay length is shorter than the phase term's scale: κt h (1 + tan ξ0) above this.
#define BRUME_AIRLIGHT_FALLBACK_EXPSCALE 0.5
// Exact HG with |g| at or above this: the weak-decay fallback places its nodes by the map δ = w tan z
// about the phase peak (w = (1 − |g|)/√|g|) instead of uniformly in ξ.
#define BRUME_AIRLIGHT_FALLBACK_PEAK_G 0.5
// ... when the ray comes within this angle (rad) of the peak; farther away the phase is smooth over the
// ray and the uniform rule holds (the map's nodes near z = π/2 cost GL-vs-CPU agreement there: 1e-3).
#define BRUME_AIRLIGHT_FALLBACK_PEAK_REACH 1.0

#endif

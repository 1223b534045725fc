// The J tables of Hong et al. (Eq. 12 / 17): airlight scattered onto a surface, integrated over its hemisphere.
//
// J_c(T, θ, n) = ∫_{hemisphere about axis A} e^{−T cos γ'} / sin γ' · [H_c(T sin γ', π/2) − H_c(T sin γ', γ' − π/2)]
//                · cos^n(angle to A) dω,
// γ' the angle between ω and the direction to the light, θ the angle between A and the light,
// T = κt d_sp. Lambertian: A = normal, n = 1 (the cos θi of the rendering equation). Phong: A = the
// reflected view direction, cos^n from the BRDF (the paper's reparameterisation: no extra cos θi).
// In light-centred coordinates the 1/sin γ' cancels the Jacobian:
//   J_c = ∫_0^π Λ_c(T, γ') Φ_n(θ, γ') dγ',  Λ_c = e^{−T} ∫_{γ'/2}^{π/2} 2 e^{−T sin γ' (tan ξ − tan(γ'/2))} p_c(cos 2ξ) dξ,
//   Φ_n = ∫_0^{2π} max(0, cos θ cos γ' + sin θ sin γ' cos φ)^n dφ.
// Stored: (n + 1) S(T, θ) e^{T} J with S = (1 + T)(1 + T sin²(θ/2)), axis a = sqrt(T / T_max) (j_axis_a), b = θ/π over all θ ∈ [0, π] (a surface
// facing away from the light, θs > π/2, or a Phong lobe pointing away from it, θs' > π/2, still receives
// airlight: J falls off smoothly there instead of stopping), layer l ↔ n = 2^(l/2)
// (lookups interpolate linearly in log2 n between layers; the (n + 1) makes that nearly flat).
#pragma once

#include <span>
#include <vector>

#include "brume/airlight/h_table.hpp"

namespace brume::airlight {

// Largest tabulated optical thickness; beyond it J̃ is held at its T_max value (see README: limits).
inline constexpr double kJTableMaxT = BRUME_AIRLIGHT_J_MAX_T;

struct JTable {
  int size_a = 0, size_b = 0, layers = 0;
  int channels = 0;       // 8 (Legendre) or 1 (exact HG)
  double exact_g = 0.0;
  std::vector<float> texels;  // (((l * size_b) + j) * size_a + i) * channels + c

  [[nodiscard]] float at(int i, int j, int l, int c) const {
    const auto idx = ((static_cast<std::size_t>(l) * static_cast<std::size_t>(size_b) + static_cast<std::size_t>(j)) *
                          static_cast<std::size_t>(size_a) +
                      static_cast<std::size_t>(i)) *
                         static_cast<std::size_t>(channels) +
                     static_cast<std::size_t>(c);
    return texels[idx];
  }
};

// Table axis for T: a = sqrt(min(T, T_max) / T_max) (J̃ changes fastest at small T).
[[nodiscard]] double j_axis_a(double T);
[[nodiscard]] double j_axis_t(double a);
// The scale S(T, θ) = (1 + T)(1 + T (1 − cos θ)/2) of the stored values: e^{T} J falls like 1/T toward
// the light (θ = 0) and like 1/T² away from it (θ = π, the airlight comes from farther), so S keeps
// the stored function nearly flat in T at every θ (with (1 + T) alone the θ > π/2 rows measured 0.7%).
[[nodiscard]] inline double j_table_scale(double T, double cos_theta) {
  return (1.0 + T) * (1.0 + 0.5 * T * (1.0 - cos_theta));
}
[[nodiscard]] inline float j_table_scale(float T, float cos_theta) {
  return (1.0f + T) * (1.0f + 0.5f * T * (1.0f - cos_theta));
}
// Phong exponent of layer l: 2^(l / BRUME_AIRLIGHT_J_LAYERS_PER_OCTAVE).
[[nodiscard]] double j_layer_exponent(int layer);

// J_c(T, θ, n) itself (not scaled) in double with the build's quadrature, any real n >= 1:
// the CPU reference of Lp,a. Legendre: out[0..7]; exact: out[0].
void j_function_exact(double T, double theta, double n, bool exact, double g, std::span<double> out);

[[nodiscard]] JTable build_j_table(int size_a, int size_b, int layers, bool exact, double g,
                                   const ParallelFor& pf = {});

// Trilinear lookup in float as GL_LINEAR on a node-centred 3-D texture does it: out[c] = J̃_c.
// a, b in [0, 1] (b = θ/π); layer_pos = 2 log2(n) clamped to [0, layers − 1].
void sample_j_table(const JTable& t, float a, float b, float layer_pos, std::span<float> out);

}  // namespace brume::airlight

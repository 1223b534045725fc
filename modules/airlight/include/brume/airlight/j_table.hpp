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
// Stored: (n + 1)(1 + T) e^{T} J, axis a = sqrt(T / T_max) (j_axis_a), b = θ/(π/2), layer l ↔ n = 2^(l/2)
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
// Phong exponent of layer l: 2^(l / BRUME_AIRLIGHT_J_LAYERS_PER_OCTAVE).
[[nodiscard]] double j_layer_exponent(int layer);

// J_c(T, θ, n) itself (not scaled) in double with the build's quadrature, any real n >= 1:
// the CPU reference of Lp,a. Legendre: out[0..7]; exact: out[0].
void j_function_exact(double T, double theta, double n, bool exact, double g, std::span<double> out);

[[nodiscard]] JTable build_j_table(int size_a, int size_b, int layers, bool exact, double g,
                                   const ParallelFor& pf = {});

// Trilinear lookup in float as GL_LINEAR on a node-centred 3-D texture does it: out[c] = J̃_c.
// a, b in [0, 1]; layer_pos = 2 log2(n) clamped to [0, layers − 1].
void sample_j_table(const JTable& t, float a, float b, float layer_pos, std::span<float> out);

}  // namespace brume::airlight

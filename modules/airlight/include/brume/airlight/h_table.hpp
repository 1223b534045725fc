// The H tables of Hong et al. (Eq. 4 / 15) in float, their parameterisation, build and GPU-equivalent lookup.
//
// Stored function (channel c): G_c(a, b) = (1 + u) · H_c(u, ξ), with
//   H_c(u, ξ) = ∫_0^ξ 2 e^{−u tan ξ'} p_c(cos 2ξ') dξ'   (= Hong's H(u, v), v = 2ξ − π/2)
//   p_c = P_c / 4π for the Legendre table (channels 0..7); the exact table has p = HG(g) in channel 0
//   and p = 1/4π in channel 1 (the cancellation test needs the isotropic G in both modes),
//   a = sqrt(u / (1 + u))          (all of u ∈ [0, ∞); row a = 1 is the closed-form limit; h_axis_a)
//   b = (2/π) atan((1 + u) tan ξ)  (resolves ξ ~ 1/u, where H changes, at every u),
//   stored at rows s = h_axis_s(b) (graded toward b = 0 and 1, where the phase peaks).
// The factor (1 + u) keeps G of order 1/2π everywhere (H ~ 1/(2π u) for large u). Texel (i, j)
// holds a = i/(A−1), s = j/(B−1): node-centred, so a lookup at texcoord (a(A−1)+½)/A is exact on nodes.
#pragma once

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "airlight_constants.h"
#include "brume/jobs/parallel_for.hpp"

namespace brume::jobs {
class JobSystem;
}

namespace brume::airlight {

// The engine's parallel_for value (engine/jobs): JobSystem::parallel_for's chunking; serial when empty.
using ParallelFor = jobs::ParallelFor;

inline constexpr int kLegendreChannels = BRUME_AIRLIGHT_MAX_ORDER + 1;

struct HTable {
  int size_a = 0;
  int size_b = 0;
  int channels = 0;          // 8 (Legendre H_0..H_7) or 2 (exact HG, isotropic)
  double exact_g = 0.0;      // the g an exact table was built for
  std::vector<float> texels;  // ((j * size_a) + i) * channels + c

  [[nodiscard]] float at(int i, int j, int c) const {
    return texels[(static_cast<std::size_t>(j) * static_cast<std::size_t>(size_a) + static_cast<std::size_t>(i)) *
                      static_cast<std::size_t>(channels) +
                  static_cast<std::size_t>(c)];
  }
};

// G_c at one (u, tan ξ) in double by adaptive quadrature (what a texel holds; also the tables' test oracle).
// legendre: channels 0..7; exact: HG(g) into out[0], isotropic into out[1]. tan_xi may be +inf (ξ = π/2).
void h_function_exact(double u, double tan_xi, bool legendre, double g, std::span<double> out);

// Table axis for u = κt h: a = sqrt(u / (1 + u)), all of u ∈ [0, ∞) (a = 1 is the closed-form limit row).
// The square root puts the first rows at u ~ 1e-5 instead of 2e-3: G changes like u ln u there, which
// linear interpolation between rows 0 and 1 of a = u/(1+u) got wrong by up to 1.4% at g = −0.9.
[[nodiscard]] inline double h_axis_a(double u) { return std::sqrt(u / (1.0 + u)); }
[[nodiscard]] inline double h_axis_u(double a) { return a * a / (1.0 - a * a); }

// Texel row s of the b axis: graded toward both ends, where the phase peaks sit (b = 0 is θ = 0, the
// forward peak; b = 1 is θ = π, the back-scatter peak at the far end of a ray), each of width ~1 − |g|.
// On each half, with x = 2 min(b, 1 − b): s = x (1 + k) / (1 + k x) / 2 (mirrored above b = ½):
// rows 1 + k times finer than uniform at the ends, 1 + k times coarser at b = ½ (where the phase is
// smooth), slopes equal at b = ½, and s linear in b at the ends (a cancelling short-ray difference
// near b = 0 stays exact to interpolation; a square-root grading measured 0.53% there).
// k = BRUME_AIRLIGHT_H_ROW_GRADING by measured error (README "Exact-HG mode across g").
[[nodiscard]] inline double h_axis_s(double b) {
  constexpr double k = BRUME_AIRLIGHT_H_ROW_GRADING;
  const double x = 2.0 * std::min(b, 1.0 - b);
  const double y = 0.5 * x * (1.0 + k) / (1.0 + k * x);
  return b <= 0.5 ? y : 1.0 - y;
}
[[nodiscard]] inline double h_axis_b(double s) {
  constexpr double k = BRUME_AIRLIGHT_H_ROW_GRADING;
  const double y = 2.0 * std::min(s, 1.0 - s);
  const double x = 0.5 * y / (1.0 + k - k * y);
  return s <= 0.5 ? x : 1.0 - x;
}

// Builds the Legendre table (8 channels) or, with exact = true, the HG(g) table. Rows in parallel.
[[nodiscard]] HTable build_h_table(int size_a, int size_b, bool exact, double g, const ParallelFor& pf = {});

// Bilinear lookup in float exactly as GL_LINEAR + CLAMP_TO_EDGE does it on a node-centred table
// (the shader reproduces this), out[c] = G_c. a and the row coordinate s = h_axis_s(b) in [0, 1].
void sample_h_table(const HTable& t, float a, float s, std::span<float> out);

}  // namespace brume::airlight

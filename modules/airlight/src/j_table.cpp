// J-table build: Λ_c(T, γ') by adaptive quadrature on a light-centred γ' grid, Φ_n by Gauss–Legendre in φ.
#include "brume/airlight/j_table.hpp"

#include <algorithm>
#include <cmath>

#include "brume/base/assert.hpp"
#include "brume/math/adaptive_quadrature.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/gauss_legendre.hpp"
#include "brume/math/hg_phase.hpp"
#include "brume/math/legendre.hpp"

namespace brume::airlight {

using math::kHalfPi;
using math::kPi;

namespace {

constexpr std::size_t kCh = kLegendreChannels;
// γ' = π s² on kPieces Gauss–Legendre pieces in s: dense near γ' = 0, where Λ changes on a 1/T scale.
constexpr int kPieces = 128;
constexpr int kNodesPerPiece = 8;
constexpr int kPhiNodes = 64;

struct GammaNode {
  double gamma, weight;  // weight includes dγ'/ds
};

std::vector<GammaNode> gamma_nodes() {
  const auto rule = math::gauss_legendre_rule(kNodesPerPiece);
  std::vector<GammaNode> nodes;
  for (int p = 0; p < kPieces; ++p) {
    const double s0 = static_cast<double>(p) / kPieces, s1 = static_cast<double>(p + 1) / kPieces;
    for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
      const double s = 0.5 * (s0 + s1) + 0.5 * (s1 - s0) * rule.nodes[q];
      nodes.push_back({kPi * s * s, 0.5 * (s1 - s0) * rule.weights[q] * 2.0 * kPi * s});
    }
  }
  return nodes;
}

// e^{T} Λ_c(T, γ') for all channels.
void lambda_scaled(double T, double gamma, bool exact, double g, std::span<double, kCh> out) {
  const double w0 = std::tan(0.5 * gamma);
  const double c = T * std::sin(gamma);
  auto f = [&](double xi, std::span<double, kCh> o) {
    const double e = xi >= kHalfPi ? 0.0 : 2.0 * std::exp(-c * (std::tan(xi) - w0));
    const double mu = std::cos(2.0 * xi);
    if (exact) {
      std::fill(o.begin(), o.end(), 0.0);
      o[0] = e * math::hg_phase(g, mu);
    } else {
      math::legendre_p_all(mu, o);
      for (auto& v : o) v *= e * math::kInvFourPi;
    }
  };
  const std::array<double, 2> br = {0.5 * gamma, kHalfPi};
  math::QuadratureOptions opt;
  opt.abs_tol = 1e-13;
  opt.rel_tol = 1e-10;
  opt.max_intervals = 100;
  const auto r = math::integrate_adaptive_n<kCh>(f, std::span<const double>(br), opt);
  for (std::size_t k = 0; k < kCh; ++k) out[k] = r.value[k];
}

// Φ_n(θ, γ') for one real exponent n by Gauss–Legendre in φ (the integrand vanishes at ±φmax).
double phi_integral(double theta, double gamma, double n, const math::GaussLegendreRule& rule) {
  const double c0 = std::cos(theta) * std::cos(gamma);
  const double c1 = std::sin(theta) * std::sin(gamma);
  double phi_max = kPi;
  if (c1 > 1e-300) phi_max = std::acos(std::clamp(-c0 / c1, -1.0, 1.0));
  double acc = 0.0;
  for (std::size_t q = 0; q < rule.nodes.size(); ++q) {
    const double ph = 0.5 * phi_max * (rule.nodes[q] + 1.0);
    acc += phi_max * rule.weights[q] * std::pow(std::max(0.0, c0 + c1 * std::cos(ph)), n);
  }
  return acc;
}

}  // namespace

void j_function_exact(double T, double theta, double n, bool exact, double g, std::span<double> out) {
  static const auto gn = gamma_nodes();
  static const auto phi_rule = math::gauss_legendre_rule(kPhiNodes);
  const std::size_t nch = exact ? 1 : kCh;
  BRUME_ASSERT(out.size() >= nch, "output too small");
  std::array<double, kCh> sum{};
  std::array<double, kCh> lam{};
  for (const auto& node : gn) {
    const double w = node.weight * phi_integral(theta, node.gamma, n, phi_rule);
    if (w == 0.0) continue;
    lambda_scaled(T, node.gamma, exact, g, std::span<double, kCh>(lam));
    for (std::size_t c = 0; c < nch; ++c) sum[c] += w * lam[c];
  }
  for (std::size_t c = 0; c < nch; ++c) out[c] = std::exp(-T) * sum[c];
}

double j_layer_exponent(int layer) {
  return std::exp2(static_cast<double>(layer) / BRUME_AIRLIGHT_J_LAYERS_PER_OCTAVE);
}

double j_axis_a(double T) { return std::sqrt(std::clamp(T, 0.0, kJTableMaxT) / kJTableMaxT); }
double j_axis_t(double a) { return a * a * kJTableMaxT; }

JTable build_j_table(int size_a, int size_b, int layers, bool exact, double g, const ParallelFor& pf) {
  BRUME_ASSERT(size_a >= 2 && size_b >= 2 && layers >= 1, "J table needs at least 2x2x1 texels");
  JTable t;
  t.size_a = size_a;
  t.size_b = size_b;
  t.layers = layers;
  t.channels = exact ? 1 : static_cast<int>(kCh);
  t.exact_g = exact ? g : 0.0;
  const std::size_t nch = static_cast<std::size_t>(t.channels);
  const std::size_t sa = static_cast<std::size_t>(size_a), sb = static_cast<std::size_t>(size_b),
                    nl = static_cast<std::size_t>(layers);
  t.texels.assign(sa * sb * nl * nch, 0.0f);

  const auto gn = gamma_nodes();
  const std::size_t ng = gn.size();
  const auto phi_rule = math::gauss_legendre_rule(kPhiNodes);
  auto run = [&](std::uint32_t count, const std::function<void(std::uint32_t, std::uint32_t)>& fn) {
    if (pf) {
      pf(count, 1, fn);
    } else {
      fn(0, count);
    }
  };

  // Φ_n(θ_j, γ'_i) for n = 2^(l/2): one pass over the φ nodes; even layers by repeated squaring of
  // v, odd layers of v^√2.
  std::vector<double> phi(sb * ng * nl, 0.0);
  run(static_cast<std::uint32_t>(size_b), [&](std::uint32_t jb, std::uint32_t je) {
    for (std::uint32_t j = jb; j < je; ++j) {
      const double theta = kPi * static_cast<double>(j) / (size_b - 1);
      for (std::size_t i = 0; i < ng; ++i) {
        const double c0 = std::cos(theta) * std::cos(gn[i].gamma);
        const double c1 = std::sin(theta) * std::sin(gn[i].gamma);
        double phi_max = kPi;
        if (c1 > 1e-300) phi_max = std::acos(std::clamp(-c0 / c1, -1.0, 1.0));
        std::vector<double> acc(nl, 0.0);
        for (std::size_t q = 0; q < phi_rule.nodes.size(); ++q) {
          const double ph = 0.5 * phi_max * (phi_rule.nodes[q] + 1.0);
          const double v = std::max(0.0, c0 + c1 * std::cos(ph));
          const double w = 0.5 * phi_max * phi_rule.weights[q] * 2.0;  // ×2: φ ∈ [−φmax, φmax]
          double even = v, odd = std::pow(v, std::sqrt(2.0));
          for (std::size_t l = 0; l < nl; l += 2) {
            acc[l] += w * even;
            if (l + 1 < nl) acc[l + 1] += w * odd;
            even *= even;
            odd *= odd;
          }
        }
        for (std::size_t l = 0; l < nl; ++l) phi[(j * ng + i) * nl + l] = acc[l];
      }
    }
  });

  // Φ vanishes for γ' > π/2 + θ (the ring is below the horizon): sum only up to its support
  // (for θ > π/2 it also vanishes below θ − π/2; those nodes add zeros).
  std::vector<std::size_t> support(sb, 0);
  for (std::size_t j = 0; j < sb; ++j)
    for (std::size_t n = 0; n < ng; ++n)
      if (phi[(j * ng + n) * nl] > 0.0) support[j] = n + 1;

  run(static_cast<std::uint32_t>(size_a), [&](std::uint32_t ib, std::uint32_t ie) {
    std::vector<std::array<double, kCh>> lam(ng);
    for (std::uint32_t i = ib; i < ie; ++i) {
      const double T = j_axis_t(static_cast<double>(i) / (size_a - 1));
      for (std::size_t n = 0; n < ng; ++n) lambda_scaled(T, gn[n].gamma, exact, g, std::span<double, kCh>(lam[n]));
      for (std::size_t j = 0; j < sb; ++j)
        for (std::size_t l = 0; l < nl; ++l) {
          std::array<double, kCh> sum{};
          for (std::size_t n = 0; n < support[j]; ++n) {
            const double w = gn[n].weight * phi[(j * ng + n) * nl + l];
            for (std::size_t c = 0; c < nch; ++c) sum[c] += w * lam[n][c];
          }
          for (std::size_t c = 0; c < nch; ++c)
            t.texels[((l * sb + j) * sa + i) * nch + c] =
                static_cast<float>(j_table_scale(T, std::cos(kPi * static_cast<double>(j) / (size_b - 1))) *
                                   (j_layer_exponent(static_cast<int>(l)) + 1.0) * sum[c]);
        }
    }
  });
  return t;
}

void sample_j_table(const JTable& t, float a, float b, float layer_pos, std::span<float> out) {
  const float pa = std::clamp(a, 0.0f, 1.0f) * static_cast<float>(t.size_a - 1);
  const float pb = std::clamp(b, 0.0f, 1.0f) * static_cast<float>(t.size_b - 1);
  const float pl = std::clamp(layer_pos, 0.0f, static_cast<float>(t.layers - 1));
  const int i0 = std::min(static_cast<int>(pa), t.size_a - 2);
  const int j0 = std::min(static_cast<int>(pb), t.size_b - 2);
  const int l0 = t.layers == 1 ? 0 : std::min(static_cast<int>(pl), t.layers - 2);
  const int l1 = t.layers == 1 ? 0 : l0 + 1;
  const float fa = pa - static_cast<float>(i0), fb = pb - static_cast<float>(j0);
  const float fl = t.layers == 1 ? 0.0f : pl - static_cast<float>(l0);
  for (int c = 0; c < t.channels; ++c) {
    auto bil = [&](int l) {
      const float v00 = t.at(i0, j0, l, c), v10 = t.at(i0 + 1, j0, l, c);
      const float v01 = t.at(i0, j0 + 1, l, c), v11 = t.at(i0 + 1, j0 + 1, l, c);
      const float lo = v00 + (v10 - v00) * fa;
      const float hi = v01 + (v11 - v01) * fa;
      return lo + (hi - lo) * fb;
    };
    const float x0 = bil(l0), x1 = bil(l1);
    out[static_cast<std::size_t>(c)] = x0 + (x1 - x0) * fl;
  }
}

}  // namespace brume::airlight

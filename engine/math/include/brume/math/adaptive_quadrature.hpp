// Adaptive Gauss–Kronrod (7/15-point) quadrature in double, for scalar and fixed-size vector integrands.
//
// Global adaptivity: the interval with the largest error estimate is bisected until the summed
// estimate is below max(abs_tol, rel_tol·|I|) or max_intervals is reached. For a vector integrand
// one subdivision serves every component and the error is the largest component's, so M related
// integrals (e.g. H_0..H_N of one (u, v)) cost one adaptive run. Breakpoints let the caller put
// known kinks or peaks at interval ends, where Gauss–Kronrod nodes never sample.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "brume/base/assert.hpp"

namespace brume::math {

struct QuadratureOptions {
  double abs_tol = 1e-13;
  double rel_tol = 1e-11;
  int max_intervals = 400;
};

template <std::size_t M>
struct QuadratureResultN {
  std::array<double, M> value{};
  double error = 0.0;   // estimated absolute error of the worst component
  int evaluations = 0;  // integrand calls
  bool converged = false;
};

namespace detail {

// Kronrod 15-point abscissae (x >= 0) and weights, Gauss 7-point weights for the odd-index nodes.
inline constexpr std::array<double, 8> kXgk = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
inline constexpr std::array<double, 8> kWgk = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr std::array<double, 4> kWg = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

template <std::size_t M>
struct Segment {
  double a, b;
  std::array<double, M> value;
  double error;
};

template <std::size_t M, class F>
Segment<M> gk15(const F& f, double a, double b) {
  const double c = 0.5 * (a + b);
  const double h = 0.5 * (b - a);
  std::array<double, M> k{}, g{};
  std::array<double, M> fc{};
  f(c, std::span<double, M>(fc));
  for (std::size_t m = 0; m < M; ++m) {
    k[m] = kWgk[7] * fc[m];
    g[m] = kWg[3] * fc[m];
  }
  for (std::size_t j = 0; j < 7; ++j) {
    std::array<double, M> f1{}, f2{};
    f(c - h * kXgk[j], std::span<double, M>(f1));
    f(c + h * kXgk[j], std::span<double, M>(f2));
    for (std::size_t m = 0; m < M; ++m) {
      const double s = f1[m] + f2[m];
      k[m] += kWgk[j] * s;
      if (j % 2 == 1) g[m] += kWg[j / 2] * s;
    }
  }
  Segment<M> seg{a, b, {}, 0.0};
  for (std::size_t m = 0; m < M; ++m) {
    seg.value[m] = k[m] * h;
    seg.error = std::max(seg.error, std::abs((k[m] - g[m]) * h));
  }
  return seg;
}

}  // namespace detail

// ∫ f over [breaks[0], breaks.back()], f(x, out) writing M values. breaks must be ascending, size >= 2.
template <std::size_t M, class F>
QuadratureResultN<M> integrate_adaptive_n(const F& f, std::span<const double> breaks,
                                          const QuadratureOptions& opt = {}) {
  BRUME_ASSERT(breaks.size() >= 2, "need at least one interval");
  std::vector<detail::Segment<M>> segs;
  segs.reserve(static_cast<std::size_t>(opt.max_intervals) + breaks.size());
  QuadratureResultN<M> r;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    if (breaks[i + 1] > breaks[i]) segs.push_back(detail::gk15<M>(f, breaks[i], breaks[i + 1]));
    r.evaluations += 15;
  }
  auto worst_first = [](const detail::Segment<M>& x, const detail::Segment<M>& y) { return x.error < y.error; };
  std::make_heap(segs.begin(), segs.end(), worst_first);
  while (true) {
    std::array<double, M> total{};
    double err = 0.0;
    for (const auto& s : segs) {
      for (std::size_t m = 0; m < M; ++m) total[m] += s.value[m];
      err += s.error;
    }
    double mag = 0.0;
    for (std::size_t m = 0; m < M; ++m) mag = std::max(mag, std::abs(total[m]));
    r.value = total;
    r.error = err;
    if (segs.empty() || err <= std::max(opt.abs_tol, opt.rel_tol * mag)) {
      r.converged = true;
      return r;
    }
    if (static_cast<int>(segs.size()) >= opt.max_intervals) return r;
    std::pop_heap(segs.begin(), segs.end(), worst_first);
    const auto w = segs.back();
    segs.pop_back();
    const double mid = 0.5 * (w.a + w.b);
    if (!(mid > w.a && mid < w.b)) {  // interval at double resolution: cannot refine further
      segs.push_back(w);
      std::push_heap(segs.begin(), segs.end(), worst_first);
      return r;
    }
    segs.push_back(detail::gk15<M>(f, w.a, mid));
    std::push_heap(segs.begin(), segs.end(), worst_first);
    segs.push_back(detail::gk15<M>(f, mid, w.b));
    std::push_heap(segs.begin(), segs.end(), worst_first);
    r.evaluations += 30;
  }
}

// Scalar convenience: ∫_a^b f(x) dx.
template <class F>
QuadratureResultN<1> integrate_adaptive(const F& f, double a, double b, const QuadratureOptions& opt = {}) {
  const std::array<double, 2> br = {a, b};
  auto fv = [&f](double x, std::span<double, 1> out) { out[0] = f(x); };
  return integrate_adaptive_n<1>(fv, std::span<const double>(br), opt);
}

}  // namespace brume::math

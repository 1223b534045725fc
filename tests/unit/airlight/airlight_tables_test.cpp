// H and J tables: texels equal their defining integrals, the u → ∞ row its closed form, lookups interpolate exactly on nodes.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/airlight/airlight_tables.hpp"
#include "brume/airlight/h_table.hpp"
#include "brume/airlight/j_table.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/rng.hpp"
#if defined(BRUME_AIRLIGHT_HAVE_JOBS)
#include "brume/jobs/job_system.hpp"
#endif

using namespace brume::airlight;
using brume::math::kHalfPi;
using brume::math::kPi;

TEST_CASE("H-table texels equal G_c = (1+u) H_c computed independently at their nodes", "[null]") {
  // A small table (33×33) built by cumulative quadrature along rows; each texel is compared with
  // one direct quadrature from 0 (h_function_exact). Both at ~1e-12, stored as float: 1e-6 relative
  // of the row's scale (float rounding 6e-8 plus accumulation over 32 steps).
  const HTable t = build_h_table(33, 33, false, 0.0);
  for (int i = 0; i < 32; i += 5)
    for (int j = 0; j < 33; j += 4) {
      const double a = i / 32.0, b = h_axis_b(j / 32.0);  // row j holds s = j/32
      const double u = a * a / (1.0 - a * a);  // a = sqrt(u / (1 + u))
      const double tan_xi = j == 32 ? std::numeric_limits<double>::infinity() : std::tan(kHalfPi * b) / (1.0 + u);
      std::array<double, kLegendreChannels> want{};
      h_function_exact(u, tan_xi, true, 0.0, want);
      for (int c = 0; c < kLegendreChannels; ++c) CHECK(t.at(i, j, c) == Approx(want[c]).margin(1e-6 / (2 * kPi)));
    }
}

TEST_CASE("The u → ∞ row of the H table is its closed form and the row just below converges to it", "[null]") {
  // (1+u) H → 2 p(0) (1 − e^{−tan(πb/2)}); the row below (a = 510/511, u = a²/(1−a²) ≈ 255) differs from
  // the limit by O(1/u) ~ 4e-3
  // relative, so it must lie within 1% of it — a check that the closed-form row joins the table.
  const HTable t = build_h_table(512, 64, true, 0.5);
  for (int j = 0; j < 64; j += 7) {
    const double b = h_axis_b(j / 63.0);
    const double p0 = (1 - 0.25) / (4 * kPi * std::pow(1 + 0.25 - 1.0, 1.5));
    const double want = j == 63 ? 2 * p0 : 2 * p0 * -std::expm1(-std::tan(kHalfPi * b));
    CHECK(t.at(511, j, 0) == Approx(want).epsilon(1e-6));
    CHECK(t.at(510, j, 0) == Approx(want).epsilon(1e-2).margin(1e-6));
  }
}

TEST_CASE("The H rows' grading is monotone, inverts exactly and is k + 1 times finer at both ends", "[null]") {
  // s = h_axis_s(b): x (1 + k) / (1 + k x) / 2 on each half (x = 2 min(b, 1 − b)). Facts checked:
  // s(0) = 0, s(½) = ½, s(1) = 1, h_axis_b inverts it, s increases, ds/db = 1 + k at b = 0 and 1 (rows
  // finer where the phase peaks) and 1/(1 + k) on both sides of b = ½ (no kink in the row spacing).
  constexpr double k = BRUME_AIRLIGHT_H_ROW_GRADING;
  CHECK(h_axis_s(0.0) == 0.0);
  CHECK(h_axis_s(0.5) == Approx(0.5).epsilon(1e-15));
  CHECK(h_axis_s(1.0) == 1.0);
  double prev = -1.0;
  for (int i = 0; i <= 1000; ++i) {
    const double b = i / 1000.0;
    const double s = h_axis_s(b);
    CHECK(s > prev);
    prev = s;
    CHECK(h_axis_b(s) == Approx(b).margin(1e-14));
  }
  const double e = 1e-7;
  CHECK(h_axis_s(e) / e == Approx(1.0 + k).epsilon(1e-5));
  CHECK((1.0 - h_axis_s(1.0 - e)) / e == Approx(1.0 + k).epsilon(1e-5));
  CHECK((h_axis_s(0.5) - h_axis_s(0.5 - e)) / e == Approx(1.0 / (1.0 + k)).epsilon(1e-5));
  CHECK((h_axis_s(0.5 + e) - h_axis_s(0.5)) / e == Approx(1.0 / (1.0 + k)).epsilon(1e-5));
}

TEST_CASE("Table lookups return texels exactly on nodes and interpolate linearly between", "[null]") {
  // The GPU-equivalent bilinear sampling: on node (i, j) the result is the texel itself (float
  // arithmetic with weights 0/1 is exact); at a cell centre it is the mean of the four corners.
  const HTable t = build_h_table(17, 9, false, 0.0);
  std::array<float, kLegendreChannels> v{};
  sample_h_table(t, 5.0f / 16.0f, 3.0f / 8.0f, v);
  for (int c = 0; c < kLegendreChannels; ++c) CHECK(v[c] == t.at(5, 3, c));
  sample_h_table(t, 5.5f / 16.0f, 3.5f / 8.0f, v);
  for (int c = 0; c < kLegendreChannels; ++c)
    CHECK(v[c] == Approx(0.25 * (t.at(5, 3, c) + t.at(6, 3, c) + t.at(5, 4, c) + t.at(6, 4, c))).epsilon(1e-6));
}

TEST_CASE("J-table texels equal (n+1) S(T, θ) e^T J computed pointwise, θ up to π", "[null]") {
  // The build batches the same quadrature (shared γ' nodes, repeated squaring for n = 2^l);
  // float storage: 1e-6 relative.
  const JTable t = build_j_table(9, 9, 4, true, 0.9);
  for (int i = 0; i < 9; i += 4)
    for (int j = 0; j < 9; j += 4)
      for (int l = 0; l < 4; ++l) {
        const double T = j_axis_t(i / 8.0), theta = kPi * j / 8.0;  // b = θ/π: rows up to θ = π
        std::array<double, 1> want{};
        j_function_exact(T, theta, j_layer_exponent(l), true, 0.9, want);
        const double scale = (1 + T) * (1 + T * (1 - std::cos(theta)) / 2);  // S(T, θ) of j_table.hpp
        CHECK(t.at(i, j, l, 0) == Approx((j_layer_exponent(l) + 1) * scale * std::exp(T) * want[0]).epsilon(1e-5).margin(1e-9));
      }
}

#if defined(BRUME_AIRLIGHT_HAVE_JOBS)
TEST_CASE("Tables built on 2 worker threads are bit-identical to the serial build", "[null]") {
  // Each texel is written by exactly one chunk with the same arithmetic, so threads change nothing.
  AirlightTablesDesc d;
  d.h_size_a = d.h_size_b = 64;
  d.j_size_a = d.j_size_b = 16;
  d.j_layers = 5;
  d.exact = true;
  d.exact_g = 0.7;
  const AirlightTables serial = build_airlight_tables(d);
  brume::jobs::JobSystem js(brume::jobs::JobSystemDesc{2, false});
  const AirlightTables threaded = build_airlight_tables(d, job_parallel_for(js));
  CHECK(serial.h_legendre.texels == threaded.h_legendre.texels);
  CHECK(serial.h_exact.texels == threaded.h_exact.texels);
  CHECK(serial.j_legendre.texels == threaded.j_legendre.texels);
  CHECK(serial.j_exact.texels == threaded.j_exact.texels);
  CHECK(!serial.j_exact.texels.empty());
}
#endif

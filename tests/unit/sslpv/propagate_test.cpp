// The float kernel: against a double dense gather, energy with and without absorption, scattering,
// the accumulation's skip, determinism across thread counts, and bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"
#include "brume/math/split_mix64.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/propagation_matrices.hpp"
#include "brume/sslpv/sslpv_error.hpp"

using namespace brume::sslpv;
using brume::jobs::JobSystem;
using brume::jobs::ParallelFor;

namespace {

constexpr int kOffsets[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

struct Medium {
  std::vector<double> st, ss, g;
};

// Double reference of one step: the dense 4x4 matrices, the factors of the paper's model.
std::vector<std::array<double, 4>> reference_step(const LpvGrid& src, const Medium& m, double dx) {
  const GridDims d = src.dims();
  std::vector<std::array<double, 4>> out(d.cells());
  const auto& ms = propagation_matrices();
  auto lin = [&](int x, int y, int z) { return (static_cast<std::size_t>(z) * d.ny + y) * d.nx + x; };
  for (int z = 0; z < static_cast<int>(d.nz); ++z)
    for (int y = 0; y < static_cast<int>(d.ny); ++y)
      for (int x = 0; x < static_cast<int>(d.nx); ++x) {
        std::array<double, 4> acc{};
        for (int s = 0; s < 6; ++s) {
          const int sx = x + kOffsets[s][0], sy = y + kOffsets[s][1], sz = z + kOffsets[s][2];
          if (sx < 0 || sy < 0 || sz < 0 || sx >= static_cast<int>(d.nx) || sy >= static_cast<int>(d.ny) ||
              sz >= static_cast<int>(d.nz))
            continue;
          const std::size_t i = lin(sx, sy, sz);
          const double a = std::exp(-m.st[i] * dx);
          const double f1 = a * ((1.0 - m.ss[i]) + m.ss[i] * m.g[i]);
          double c[4];
          for (int k = 0; k < 4; ++k)
            c[k] = static_cast<double>(src.at(k, static_cast<std::uint32_t>(sx), static_cast<std::uint32_t>(sy),
                                              static_cast<std::uint32_t>(sz))) *
                   (k == 0 ? a : f1);
          for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k) acc[r] += ms[s][r][k] * c[k];
        }
        out[lin(x, y, z)] = acc;
      }
  return out;
}

// Flux (as sum of c00) that one step sends from the grid into the cells outside it.
double c0_leaving(const LpvGrid& g, double band0, double band1) {
  const GridDims d = g.dims();
  const auto& ms = propagation_matrices();
  double lost = 0.0;
  for (int z = 0; z < static_cast<int>(d.nz); ++z)
    for (int y = 0; y < static_cast<int>(d.ny); ++y)
      for (int x = 0; x < static_cast<int>(d.nx); ++x)
        for (int s = 0; s < 6; ++s) {
          // Source at (x, y, z); its destination sits at source - offset.
          const int dx = x - kOffsets[s][0], dy = y - kOffsets[s][1], dz = z - kOffsets[s][2];
          if (dx >= 0 && dy >= 0 && dz >= 0 && dx < static_cast<int>(d.nx) && dy < static_cast<int>(d.ny) &&
              dz < static_cast<int>(d.nz))
            continue;
          for (int k = 0; k < 4; ++k)
            lost += ms[s][0][k] * (k == 0 ? band0 : band1) *
                    static_cast<double>(g.at(k, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                                             static_cast<std::uint32_t>(z)));
        }
  return lost;
}

void fill_random(LpvGrid& g, std::uint64_t seed) {
  brume::math::SplitMix64 rng(seed);
  const GridDims d = g.dims();
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x) {
        // A physical intensity: c0 >= |band 1| * sqrt(3) keeps I >= 0 everywhere.
        const float c0 = static_cast<float>(rng.uniform_double());
        g.at(0, x, y, z) = c0;
        for (int k = 1; k < 4; ++k) g.at(k, x, y, z) = c0 * static_cast<float>(0.5 * (2.0 * rng.uniform_double() - 1.0));
      }
}

LpvPropagator make(GridDims d, MediumParams p, std::uint32_t skip = 2) {
  auto m = LpvMedium::homogeneous(d, p, 0.1);
  REQUIRE(m.ok());
  auto pr = LpvPropagator::create(std::move(*m), {skip});
  REQUIRE(pr.ok());
  return std::move(*pr);
}

}  // namespace

TEST_CASE("One float step equals the double dense gather on a heterogeneous grid", "[null]") {
  const GridDims d{7, 5, 6};
  Medium m;
  brume::math::SplitMix64 rng(7);
  for (std::size_t i = 0; i < d.cells(); ++i) {
    m.st.push_back(5.0 * rng.uniform_double());
    m.ss.push_back(rng.uniform_double());
    m.g.push_back(2.0 * rng.uniform_double() - 1.0);
  }
  // The whole range's ends too: sigma_s' = 0 and 1, g = -1 and 1, sigma_t = 0.
  m.st[0] = 0.0, m.ss[1] = 0.0, m.ss[2] = 1.0, m.g[3] = -1.0, m.g[4] = 1.0;
  auto med = LpvMedium::heterogeneous(d, m.st, m.ss, m.g, 0.25);
  REQUIRE(med.ok());
  auto p = LpvPropagator::create(std::move(*med));
  REQUIRE(p.ok());
  fill_random(p->current(), 11);
  const auto ref = reference_step(p->current(), m, 0.25);
  p->step();
  double worst = 0.0;
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x, ++i)
        for (int k = 0; k < 4; ++k)
          worst = std::fmax(worst, std::fabs(static_cast<double>(p->current().at(k, x, y, z)) - ref[i][k]));
  // Inputs are <= 1 and about 24 float products add up per entry: float rounding is ~1e-7.
  CHECK(worst < 2e-6);
}

TEST_CASE("Without absorption or scattering a step keeps the flux, less exactly what leaves the grid", "[null]") {
  for (const GridDims d : {GridDims{16, 16, 16}, GridDims{5, 9, 3}, GridDims{1, 1, 1}, GridDims{1, 7, 1}}) {
    LpvPropagator p = make(d, {0.0, 0.0, 0.0});
    fill_random(p.current(), d.nx * 100u + d.ny);
    for (int s = 0; s < 12; ++s) {
      const double before = p.current().sum_c0();
      const double leaving = c0_leaving(p.current(), 1.0, 1.0);
      p.step();
      const double after = p.current().sum_c0();
      INFO("grid " << d.nx << "x" << d.ny << "x" << d.nz << " step " << s);
      CHECK(std::fabs(after - (before - leaving)) <= 1e-6 * before + 1e-30);
    }
  }
}

TEST_CASE("Interior light keeps its flux to float rounding while it has not reached the border", "[null]") {
  LpvPropagator p = make({33, 33, 33}, {0.0, 0.0, 0.0});
  p.current().at(0, 16, 16, 16) = 1.0f;
  p.current().at(3, 16, 16, 16) = 0.4f;  // a beam toward +x
  // The net flux vector (band 1 summed over the grid) only shrinks, by r = sum_s M_s[3][3] per step
  // (the c00 -> c11 entries of the +-x sides cancel): the scheme's inherent loss of direction.
  double r = 0.0;
  for (const Mat4& m : propagation_matrices()) r += m[3][3];
  double worst = 0.0;
  // After k steps light sits at most k cells from the source: 16 steps stay inside.
  for (int s = 1; s <= 16; ++s) {
    p.step();
    worst = std::fmax(worst, std::fabs(p.current().sum_c0() - 1.0));
    double c11 = 0.0;
    for (std::uint32_t z = 0; z < 33; ++z)
      for (std::uint32_t y = 0; y < 33; ++y)
        for (std::uint32_t x = 0; x < 33; ++x) c11 += static_cast<double>(p.current().at(3, x, y, z));
    // Absolute: the sum cancels +-0.037 c00 terms of order 1/s^2 in float.
    INFO("step " << s);
    CHECK(std::fabs(c11 - 0.4 * std::pow(r, s)) < 2e-6);
  }
  CHECK(worst < 1e-5);
}

TEST_CASE("Absorption scales each transfer by exp(-sigma_t dx); scattering leaves band 0 alone", "[null]") {
  const GridDims d{9, 8, 7};
  const double dx = 0.1;
  for (const MediumParams mp : {MediumParams{3.0, 0.0, 0.0}, MediumParams{0.5, 0.7, 0.4}, MediumParams{10.0, 1.0, -1.0}}) {
    LpvPropagator p = make(d, mp);
    fill_random(p.current(), 5);
    const double a = std::exp(-mp.sigma_t * dx);
    const double f1 = a * ((1.0 - mp.sigma_s_prime) + mp.sigma_s_prime * mp.g);
    for (int s = 0; s < 6; ++s) {
      const double before = p.current().sum_c0();
      const double leaving = c0_leaving(p.current(), a, f1);
      p.step();
      CHECK(std::fabs(p.current().sum_c0() - (a * before - leaving)) <= 1e-6 * before);
    }
  }
}

TEST_CASE("Isotropic full scattering (sigma_s' = 1, g = 0) removes band 1 before the step", "[null]") {
  LpvPropagator p = make({6, 6, 6}, {0.0, 1.0, 0.0});
  for (int k = 1; k < 4; ++k) p.current().at(k, 3, 2, 4) = 0.5f;  // band 1 only
  p.step();
  for (int k = 0; k < 4; ++k)
    for (std::uint32_t z = 0; z < 6; ++z)
      for (std::uint32_t y = 0; y < 6; ++y)
        for (std::uint32_t x = 0; x < 6; ++x) CHECK(p.current().at(k, x, y, z) == 0.0f);
  // g = 1 with sigma_s' = 1 is indistinguishable from no scattering (the paper's limit).
  LpvPropagator a = make({6, 6, 6}, {0.0, 1.0, 1.0});
  LpvPropagator b = make({6, 6, 6}, {0.0, 0.0, 0.0});
  fill_random(a.current(), 3);
  fill_random(b.current(), 3);
  a.run(3);
  b.run(3);
  for (int k = 0; k < 4; ++k)
    CHECK(std::memcmp(a.current().data(k), b.current().data(k), sizeof(float) * 8 * 8 * 8) == 0);
}

TEST_CASE("The accumulation grid holds g_skip + ... + g_S", "[null]") {
  const GridDims d{6, 5, 4};
  for (const std::uint32_t skip : {0u, 1u, 2u, 5u, 9u}) {
    LpvPropagator p = make(d, {1.0, 0.3, 0.2}, skip);
    fill_random(p.current(), 9);
    p.reset_steps();
    std::vector<double> sum(d.cells(), 0.0);
    auto add = [&](std::uint32_t k) {
      if (k < skip) return;
      std::size_t i = 0;
      for (std::uint32_t z = 0; z < d.nz; ++z)
        for (std::uint32_t y = 0; y < d.ny; ++y)
          for (std::uint32_t x = 0; x < d.nx; ++x) sum[i++] += static_cast<double>(p.current().at(0, x, y, z));
    };
    add(0);
    for (std::uint32_t k = 1; k <= 8; ++k) {
      p.step();
      add(k);
    }
    std::size_t i = 0;
    double worst = 0.0;
    for (std::uint32_t z = 0; z < d.nz; ++z)
      for (std::uint32_t y = 0; y < d.ny; ++y)
        for (std::uint32_t x = 0; x < d.nx; ++x)
          worst = std::fmax(worst, std::fabs(static_cast<double>(p.accumulated().at(0, x, y, z)) - sum[i++]));
    INFO("skip " << skip);
    CHECK(worst < 1e-5);
    if (skip > 8) CHECK(p.accumulated().sum_c0() == 0.0);
  }
}

TEST_CASE("The kernel is bit-identical serial and on 1, 2 and 5 worker threads", "[null]") {
  const GridDims d{24, 19, 17};
  auto run = [&](const ParallelFor& pf) {
    LpvPropagator p = make(d, {2.0, 0.5, 0.3});
    fill_random(p.current(), 21);
    p.reset_steps();
    p.run(10, pf);
    return p;
  };
  const LpvPropagator serial = run(ParallelFor{});
  const std::size_t bytes = sizeof(float) * (d.nx + 2) * (d.ny + 2) * (d.nz + 2);
  for (const std::uint32_t workers : {1u, 2u, 5u}) {
    JobSystem js(brume::jobs::JobSystemDesc{workers, false});
    const LpvPropagator par = run(ParallelFor(js));
    for (int k = 0; k < 4; ++k) {
      CHECK(std::memcmp(serial.current().data(k), par.current().data(k), bytes) == 0);
      CHECK(std::memcmp(serial.accumulated().data(k), par.accumulated().data(k), bytes) == 0);
    }
  }
}

TEST_CASE("Bad grids and media are rejected naming the parameter, its value and the cell", "[null]") {
  const int grid = static_cast<int>(SslpvErrc::bad_grid);
  const int med = static_cast<int>(SslpvErrc::bad_medium);
  for (const GridDims d : {GridDims{0, 4, 4}, GridDims{4, 0, 4}, GridDims{4, 4, 513}}) {
    auto m = LpvMedium::homogeneous(d, {}, 1.0);
    REQUIRE_FALSE(m.ok());
    CHECK(m.error().code == grid);
    CHECK(m.error().message.find("grid resolution") != std::string::npos);
  }
  const double nan = std::nan("");
  struct Case {
    MediumParams p;
    double cell;
    const char* field;
  };
  const Case cases[] = {{{-0.1, 0, 0}, 1, "sigma_t"}, {{nan, 0, 0}, 1, "sigma_t"},  {{0, -0.01, 0}, 1, "sigma_s'"},
                        {{0, 1.01, 0}, 1, "sigma_s'"}, {{0, 0, 1.5}, 1, "g = 1.5"}, {{0, 0, nan}, 1, "g = nan"},
                        {{0, 0, 0}, 0.0, "cell_size"}, {{0, 0, 0}, -1, "cell_size"}};
  for (const Case& c : cases) {
    auto m = LpvMedium::homogeneous({2, 2, 2}, c.p, c.cell);
    REQUIRE_FALSE(m.ok());
    CHECK(m.error().code == med);
    INFO(m.error().message);
    CHECK(m.error().message.find(c.field) != std::string::npos);
  }
  std::vector<double> st(8, 0.0), ss(8, 0.0), g(8, 0.0), short_g(7, 0.0);
  g[5] = -2.0;
  auto bad_cell = LpvMedium::heterogeneous({2, 2, 2}, st, ss, g, 1.0);
  REQUIRE_FALSE(bad_cell.ok());
  CHECK(bad_cell.error().message.find("cell (1, 0, 1)") != std::string::npos);
  auto bad_size = LpvMedium::heterogeneous({2, 2, 2}, st, ss, short_g, 1.0);
  REQUIRE_FALSE(bad_size.ok());
  CHECK(bad_size.error().message.find("7 values") != std::string::npos);
}

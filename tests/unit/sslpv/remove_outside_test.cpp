// The over-dissipation fix (LpvMedium::remove_outside): cells outside the object keep the light
// that reaches them for one step and pass none of it on.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "brume/math/split_mix64.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sslpv_error.hpp"

using namespace brume::sslpv;

namespace {

// Cells whose centre lies within r cells of the grid's centre.
std::vector<std::uint8_t> sphere_occupancy(GridDims d, double r) {
  std::vector<std::uint8_t> occ(d.cells());
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x, ++i) {
        const double px = x + 0.5 - 0.5 * d.nx, py = y + 0.5 - 0.5 * d.ny, pz = z + 0.5 - 0.5 * d.nz;
        occ[i] = px * px + py * py + pz * pz <= r * r ? 1 : 0;
      }
  return occ;
}

// A physical intensity (c0 >= sqrt(3) |band 1|) in the cells where occ is nonzero, zero elsewhere.
void fill_inside(LpvGrid& g, const std::vector<std::uint8_t>& occ, std::uint64_t seed) {
  brume::math::SplitMix64 rng(seed);
  const GridDims d = g.dims();
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x, ++i) {
        const float c0 = occ[i] != 0 ? static_cast<float>(rng.uniform_double()) : 0.0f;
        g.at(0, x, y, z) = c0;
        for (int k = 1; k < 4; ++k) g.at(k, x, y, z) = c0 * static_cast<float>(0.5 * (2.0 * rng.uniform_double() - 1.0));
      }
}

double sum_c0(const LpvGrid& g, const std::vector<std::uint8_t>& occ, bool inside) {
  const GridDims d = g.dims();
  double s = 0.0;
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x, ++i)
        if ((occ[i] != 0) == inside) s += static_cast<double>(g.at(0, x, y, z));
  return s;
}

LpvPropagator make(GridDims d, MediumParams p, const std::vector<std::uint8_t>* occ) {
  auto m = LpvMedium::homogeneous(d, p, 0.1);
  REQUIRE(m.ok());
  if (occ != nullptr) REQUIRE(m->remove_outside(*occ).ok());
  auto pr = LpvPropagator::create(std::move(*m));
  REQUIRE(pr.ok());
  return std::move(*pr);
}

}  // namespace

TEST_CASE("remove_outside on a grid wholly inside the object changes nothing", "[null]") {
  for (const GridDims d : {GridDims{9, 7, 5}, GridDims{16, 16, 16}, GridDims{1, 1, 1}}) {
    const std::vector<std::uint8_t> all(d.cells(), 1);
    LpvPropagator plain = make(d, {1.5, 0.4, 0.2}, nullptr);
    LpvPropagator fixed = make(d, {1.5, 0.4, 0.2}, &all);
    fill_inside(plain.current(), all, 5);
    fill_inside(fixed.current(), all, 5);
    plain.reset_steps();
    fixed.reset_steps();
    plain.run(12);
    fixed.run(12);
    const std::size_t bytes = sizeof(float) * (d.nx + 2) * (d.ny + 2) * (d.nz + 2);
    for (int k = 0; k < 4; ++k) {
      CHECK(std::memcmp(plain.current().data(k), fixed.current().data(k), bytes) == 0);
      CHECK(std::memcmp(plain.accumulated().data(k), fixed.accumulated().data(k), bytes) == 0);
    }
  }
}

TEST_CASE("With the fix a step moves the inside light, sending out exactly what crosses the surface", "[null]") {
  // No absorption or scattering, a sphere of radius 6 cells in 16^3: the inside cells are at least
  // one cell from the border, so nothing reaches the grid's closed boundary. Flux is conserved by
  // the scheme, so after each step: inside flux + the flux now in the outside cells = the inside
  // flux before (the outside cells passed theirs on to nobody), and outside cells not next to the
  // sphere stay exactly zero.
  const GridDims d{16, 16, 16};
  const auto occ = sphere_occupancy(d, 6.0);
  LpvPropagator p = make(d, {0.0, 0.0, 0.0}, &occ);
  fill_inside(p.current(), occ, 9);
  p.reset_steps();
  const auto inside = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= 16 || y >= 16 || z >= 16) return false;
    return occ[(static_cast<std::size_t>(z) * 16 + static_cast<std::size_t>(y)) * 16 + static_cast<std::size_t>(x)] != 0;
  };
  double before = sum_c0(p.current(), occ, true);
  const double start = before;
  for (int s = 0; s < 12; ++s) {
    p.step();
    const double in = sum_c0(p.current(), occ, true), out = sum_c0(p.current(), occ, false);
    CHECK(std::fabs(in + out - before) <= 2e-6 * start);
    CHECK(out > 0.0);
    before = in;
    for (int z = 0; z < 16; ++z)
      for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
          if (inside(x, y, z)) continue;
          const bool next_to = inside(x - 1, y, z) || inside(x + 1, y, z) || inside(x, y - 1, z) ||
                               inside(x, y + 1, z) || inside(x, y, z - 1) || inside(x, y, z + 1);
          if (next_to) continue;
          for (int k = 0; k < 4; ++k)
            REQUIRE(p.current().at(k, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                                   static_cast<std::uint32_t>(z)) == 0.0f);
        }
  }
  // The light is leaving: after 12 steps of 6-cell radius most of it has gone.
  CHECK(before < 0.5 * start);
}

TEST_CASE("Without the fix light outside the object spreads through the grid; with it, it does not", "[null]") {
  // The Fig. 8 mechanism in one number: the accumulated flux in cells more than one cell away from
  // the sphere. Without the fix it grows with the steps; with it, it is exactly zero.
  const GridDims d{20, 20, 20};
  const auto occ = sphere_occupancy(d, 5.0);
  const auto far_flux = [&](const LpvGrid& g) {
    double s = 0.0;
    for (std::uint32_t z = 0; z < 20; ++z)
      for (std::uint32_t y = 0; y < 20; ++y)
        for (std::uint32_t x = 0; x < 20; ++x) {
          const double px = x + 0.5 - 10.0, py = y + 0.5 - 10.0, pz = z + 0.5 - 10.0;
          if (std::sqrt(px * px + py * py + pz * pz) > 5.0 + 2.0) s += static_cast<double>(g.at(0, x, y, z));
        }
    return s;
  };
  LpvPropagator plain = make(d, {0.5, 0.3, 0.0}, nullptr);
  LpvPropagator fixed = make(d, {0.5, 0.3, 0.0}, &occ);
  fill_inside(plain.current(), occ, 3);
  fill_inside(fixed.current(), occ, 3);
  plain.reset_steps();
  fixed.reset_steps();
  plain.run(16);
  fixed.run(16);
  CHECK(far_flux(plain.accumulated()) > 0.05 * plain.accumulated().sum_c0());
  CHECK(far_flux(fixed.accumulated()) == 0.0);
}

TEST_CASE("remove_outside rejects an occupancy of the wrong size, naming both sizes", "[null]") {
  auto m = LpvMedium::homogeneous({4, 4, 4}, {1.0, 0.0, 0.0}, 0.1);
  REQUIRE(m.ok());
  const std::vector<std::uint8_t> occ(63, 1);
  const auto st = m->remove_outside(occ);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == static_cast<int>(SslpvErrc::bad_medium));
  const std::string& msg = st.error().message;
  CHECK(msg.find("remove_outside") != std::string::npos);
  CHECK(msg.find("63 values") != std::string::npos);
  CHECK(msg.find("64 cells") != std::string::npos);
}

TEST_CASE("Across a one-cell air gap the unlit slab gets light without the fix and none with it", "[null]") {
  // Slabs x = 4..6 and x = 8..10 (all of y, z) in a closed 16 x 6 x 6 grid; light in the left slab.
  const GridDims d{16, 6, 6};
  std::vector<std::uint8_t> occ(d.cells()), lit(d.cells());
  for (std::size_t i = 0; i < occ.size(); ++i) {
    const std::size_t x = i % d.nx;
    occ[i] = (x >= 4 && x <= 6) || (x >= 8 && x <= 10) ? 1 : 0;
    lit[i] = x >= 4 && x <= 6 ? 1 : 0;
  }
  const auto unlit_flux = [&](const LpvGrid& g) {
    double s = 0.0;
    for (std::uint32_t z = 0; z < d.nz; ++z)
      for (std::uint32_t y = 0; y < d.ny; ++y)
        for (std::uint32_t x = 8; x <= 10; ++x) s += static_cast<double>(g.at(0, x, y, z));
    return s;
  };
  LpvPropagator plain = make(d, {0.5, 0.6, 0.0}, nullptr);
  LpvPropagator fixed = make(d, {0.5, 0.6, 0.0}, &occ);
  fill_inside(plain.current(), lit, 11);
  fill_inside(fixed.current(), lit, 11);
  plain.reset_steps();
  fixed.reset_steps();
  plain.run(24);
  fixed.run(24);
  CHECK(unlit_flux(plain.accumulated()) > 0.01 * plain.accumulated().sum_c0());
  CHECK(unlit_flux(fixed.accumulated()) == 0.0);
}

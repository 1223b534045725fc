// The crossing readout (crossing_scales): exitance from the light a cell passes across its face toward
// the normal, summed over the steps, so each packet that leaves the object is counted once.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sh2.hpp"

using namespace brume::sslpv;

namespace {

constexpr std::uint32_t kN = 10, kLo = 2, kHi = 7;  // a 6^3 cube in a closed 10^3 grid of unit cells

bool inside(int x, int y, int z) {
  auto in = [](int v) { return v >= static_cast<int>(kLo) && v <= static_cast<int>(kHi); };
  return in(x) && in(y) && in(z);
}

struct Case {
  double sigma_a_dx;  // absorption over one cell
  double s;           // the medium's scattering parameter sigma_s' in [0, 1]
};

struct Balance {
  double injected = 0;
  double crossing_sum = 0;    // the readout's exitance summed over the cube's faces (unit face area)
  double hemisphere_sum = 0;  // the same with the paper's readout
  double air_after = 0;       // what the empty cells hold one step later (counted independently)
  double worst_face = 0;      // largest |readout - what that face's air cell received|, relative to the peak
};

// E = 1 at normal incidence on the cube's top face (a clamped cosine lobe about -z of flux 1 per
// top cell), skip 0; `steps` steps, then the readout over every face of the cube against what the
// air cells beside those faces received, which needs one more step to arrive there.
Balance run(Case c, std::uint32_t steps) {
  const GridDims d{kN, kN, kN};
  auto medium = LpvMedium::homogeneous(d, {c.sigma_a_dx, c.s, 0.0}, 1.0);
  REQUIRE(medium.ok());
  std::vector<std::uint8_t> occ(d.cells());
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < kN; ++z)
    for (std::uint32_t y = 0; y < kN; ++y)
      for (std::uint32_t x = 0; x < kN; ++x, ++i)
        occ[i] = inside(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)) ? 1 : 0;
  REQUIRE(medium->remove_outside(occ).ok());
  const LpvMedium factors = *medium;
  auto p = LpvPropagator::create(std::move(*medium), {.skip = 0});
  REQUIRE(p.ok());
  const Sh2 lobe = sh2_clamped_cosine({0.0, 0.0, -1.0});
  Balance b;
  for (std::uint32_t y = kLo; y <= kHi; ++y)
    for (std::uint32_t x = kLo; x <= kHi; ++x) {
      for (int k = 0; k < 4; ++k) p->current().at(k, x, y, kHi) = static_cast<float>(lobe[k] / M_PI);
      b.injected += 1.0;
    }
  p->reset_steps();
  p->run(steps);
  const LpvGrid acc = p->accumulated();
  p->step();
  const LpvGrid& later = p->accumulated();
  const CrossingScales cs = crossing_scales(p->transfers()[0]);
  const int dirs[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  std::vector<double> faces, received;
  for (std::uint32_t z = kLo; z <= kHi; ++z)
    for (std::uint32_t y = kLo; y <= kHi; ++y)
      for (std::uint32_t x = kLo; x <= kHi; ++x) {
        const std::size_t j = acc.index(x, y, z);
        const double f0 = factors.band0()[j], f1 = factors.band1()[j];
        Sh2 a{}, scaled{};
        for (int k = 0; k < 4; ++k) a[k] = acc.at(k, x, y, z);
        scaled[0] = cs.band0 * f0 * a[0];
        for (int k = 1; k < 4; ++k) scaled[k] = cs.band1 * f1 * a[k];
        for (const auto& dv : dirs) {
          const int ax = static_cast<int>(x) + dv[0], ay = static_cast<int>(y) + dv[1], az = static_cast<int>(z) + dv[2];
          if (inside(ax, ay, az)) continue;
          const Dir3 n{static_cast<double>(dv[0]), static_cast<double>(dv[1]), static_cast<double>(dv[2])};
          const double flux = M_PI * sh2_exit_factor(scaled, n);
          b.crossing_sum += flux;
          b.hemisphere_sum += M_PI * sh2_exit_factor(a, n);
          faces.push_back(flux);
          received.push_back(2.0 * std::sqrt(M_PI) *
                             later.at(0, static_cast<std::uint32_t>(ax), static_cast<std::uint32_t>(ay),
                                      static_cast<std::uint32_t>(az)));
        }
      }
  for (std::uint32_t z = 0; z < kN; ++z)
    for (std::uint32_t y = 0; y < kN; ++y)
      for (std::uint32_t x = 0; x < kN; ++x)
        if (!inside(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)))
          b.air_after += 2.0 * std::sqrt(M_PI) * later.at(0, x, y, z);
  double peak = 0;
  for (double v : received) peak = std::max(peak, v);
  for (std::size_t k = 0; k < faces.size(); ++k) b.worst_face = std::max(b.worst_face, std::fabs(faces[k] - received[k]) / peak);
  return b;
}

}  // namespace

TEST_CASE("Crossing readout: each face's exitance is the flux its empty neighbour received", "[sslpv][readout]") {
  // Every air cell beside the cube touches exactly one cube cell and passes nothing on, so what it
  // holds is what crossed that one face: the readout must reproduce it face by face (float sums in
  // another order: 1e-5 of the peak), and the two totals agree.
  const Case cases[] = {{0.0, 0.0}, {0.0, 0.5}, {0.0, 1.0}, {0.01, 0.3}, {0.3, 1.0}, {2.0, 0.0}};
  for (const Case& c : cases)
    for (std::uint32_t steps : {1u, 7u, 40u}) {
      CAPTURE(c.sigma_a_dx, c.s, steps);
      const Balance b = run(c, steps);
      CHECK(b.worst_face < 1e-5);
      CHECK(std::fabs(b.crossing_sum - b.air_after) <= 1e-5 * b.air_after);
    }
}

TEST_CASE("Crossing readout: a non-absorbing object gives out what entered, the hemisphere readout more",
          "[sslpv][readout]") {
  // sigma_a = 0: every packet eventually leaves (the cube sits inside empty cells, none reaches the
  // closed border), so at convergence the exitance summed over the surface is the injected flux, up
  // to what is still in flight after 600 steps and float rounding (measured 1 - 1.5e-7 for s = 0,
  // 0.5 and 1).
  for (double s : {0.0, 0.5, 1.0}) {
    CAPTURE(s);
    const Balance b = run({0.0, s}, 600);
    const double crossing = b.crossing_sum / b.injected, hemi = b.hemisphere_sum / b.injected;
    CAPTURE(crossing, hemi);
    CHECK(std::fabs(crossing - 1.0) < 1e-5);
    // The paper's readout takes the accumulated intensity as the radiance of an area light: a packet
    // counts once per step it stays in a surface cell, and the sum exceeds what can ever leave
    // (measured 3.31, 2.93, 2.60 times the injected flux for s = 0, 0.5, 1).
    CHECK(hemi > 1.5);
  }
  // With absorption less leaves, and the readout stays within what was injected.
  for (double a : {0.01, 0.1, 1.0}) {
    const Balance b = run({a, 1.0}, 600);
    CAPTURE(a, b.crossing_sum / b.injected);
    CHECK(b.crossing_sum < b.injected);
    CHECK(b.crossing_sum > 0.0);
  }
}

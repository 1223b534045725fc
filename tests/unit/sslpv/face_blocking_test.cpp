// The sub-cell blocking potential (LpvFaceBlocking): the transfer across a face is scaled by its
// transmittance 1 - coverage, and nothing else changes.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "brume/math/split_mix64.hpp"
#include "brume/sslpv/lpv_face_blocking.hpp"
#include "brume/sslpv/lpv_propagator.hpp"

using namespace brume::sslpv;

namespace {

constexpr GridDims kDims{9, 7, 6};

LpvPropagator make(double s) {
  auto m = LpvMedium::homogeneous(kDims, {0.2, s, 0.3}, 1.0);
  REQUIRE(m.ok());
  auto p = LpvPropagator::create(std::move(*m), {.skip = 0});
  REQUIRE(p.ok());
  return std::move(*p);
}

// A physical intensity (c0 >= sqrt(3) |band 1|) in every cell.
void fill(LpvGrid& g, std::uint64_t seed) {
  brume::math::SplitMix64 rng(seed);
  for (std::uint32_t z = 0; z < kDims.nz; ++z)
    for (std::uint32_t y = 0; y < kDims.ny; ++y)
      for (std::uint32_t x = 0; x < kDims.nx; ++x) {
        const float c0 = static_cast<float>(rng.uniform_double());
        g.at(0, x, y, z) = c0;
        for (int k = 1; k < 4; ++k) g.at(k, x, y, z) = c0 * static_cast<float>(0.5 * (2.0 * rng.uniform_double() - 1.0));
      }
}

}  // namespace

TEST_CASE("Face blocking with every face open is the unblocked kernel, bit for bit", "[sslpv][blocking]") {
  for (double s : {0.0, 0.5, 1.0}) {
    LpvPropagator p = make(s);
    fill(p.current(), 7);
    p.reset_steps();
    LpvPropagator q = p;
    p.run(5);
    // The blocked gather over the same arrays with all faces open (set_face_blocking with no face
    // covered keeps the fast kernel, so the blocked one is called directly).
    const LpvFaceBlocking open(kDims);
    CHECK_FALSE(open.any());
    auto m = LpvMedium::homogeneous(kDims, {0.2, s, 0.3}, 1.0);
    REQUIRE(m.ok());
    LpvGrid a = q.current(), b(kDims), acc = q.accumulated();
    for (int step = 0; step < 5; ++step) {
      GridArrays g{};
      for (int k = 0; k < 4; ++k) {
        g.src[k] = a.data(k);
        g.dst[k] = b.data(k);
        g.acc[k] = acc.data(k);
      }
      g.f0 = m->band0();
      g.f1 = m->band1();
      propagate_cells_blocked(g, kDims, q.transfers(), open, 0, kDims.cells(), true);
      std::swap(a, b);
    }
    for (int k = 0; k < 4; ++k) {
      const std::size_t n = std::size_t{kDims.nx + 2} * (kDims.ny + 2) * (kDims.nz + 2);
      CHECK(std::memcmp(a.data(k), p.current().data(k), n * sizeof(float)) == 0);
      CHECK(std::memcmp(acc.data(k), p.accumulated().data(k), n * sizeof(float)) == 0);
    }
  }
}

TEST_CASE("A face of coverage c passes 1 - c of what crosses it, the other faces are untouched", "[sslpv][blocking]") {
  // One lit cell A = (4, 3, 2); its +x face is covered by c. After one step its +x neighbour holds
  // (1 - c) times what it holds without blocking, in every coefficient; the five other neighbours
  // hold exactly what they hold without blocking.
  for (double c : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    CAPTURE(c);
    LpvPropagator free = make(0.4), blocked = make(0.4);
    for (LpvPropagator* p : {&free, &blocked}) {
      p->current().at(0, 4, 3, 2) = 1.0f;
      p->current().at(3, 4, 3, 2) = 0.4f;
      p->current().at(1, 4, 3, 2) = -0.2f;
      p->reset_steps();
    }
    LpvFaceBlocking b(kDims);
    REQUIRE(b.set_coverage(0, 4, 3, 2, c).ok());
    REQUIRE(blocked.set_face_blocking(std::move(b)).ok());
    free.step();
    blocked.step();
    const float t = static_cast<float>(1.0 - c);
    for (int k = 0; k < 4; ++k) {
      CHECK(blocked.current().at(k, 5, 3, 2) == Approx(t * free.current().at(k, 5, 3, 2)).margin(1e-7));
      for (const auto& n : {std::array<std::uint32_t, 3>{3, 3, 2}, {4, 2, 2}, {4, 4, 2}, {4, 3, 1}, {4, 3, 3}})
        CHECK(blocked.current().at(k, n[0], n[1], n[2]) == free.current().at(k, n[0], n[1], n[2]));
    }
  }
}

TEST_CASE("A fully covered wall of faces lets no light through, in either direction", "[sslpv][blocking]") {
  LpvPropagator p = make(0.8);
  // Light only left of the wall between x = 3 and x = 4.
  for (std::uint32_t z = 0; z < kDims.nz; ++z)
    for (std::uint32_t y = 0; y < kDims.ny; ++y) p.current().at(0, 1, y, z) = 1.0f;
  p.reset_steps();
  LpvFaceBlocking b(kDims);
  for (std::uint32_t z = 0; z < kDims.nz; ++z)
    for (std::uint32_t y = 0; y < kDims.ny; ++y) REQUIRE(b.set_coverage(0, 3, y, z, 1.0).ok());
  REQUIRE(p.set_face_blocking(std::move(b)).ok());
  p.run(40);
  double left = 0, right = 0;
  for (std::uint32_t z = 0; z < kDims.nz; ++z)
    for (std::uint32_t y = 0; y < kDims.ny; ++y)
      for (std::uint32_t x = 0; x < kDims.nx; ++x) (x <= 3 ? left : right) += p.accumulated().at(0, x, y, z);
  CHECK(left > 0.0);
  CHECK(right == 0.0);
}

TEST_CASE("Face blocking errors name the axis, the cell and the value", "[sslpv][blocking]") {
  LpvFaceBlocking b(kDims);
  const auto bad_axis = b.set_coverage(3, 0, 0, 0, 0.5);
  REQUIRE_FALSE(bad_axis.ok());
  CHECK(bad_axis.error().message.find("axis = 3") != std::string::npos);
  const auto bad_cell = b.set_coverage(0, 9, 0, 0, 0.5);
  REQUIRE_FALSE(bad_cell.ok());
  CHECK(bad_cell.error().message.find("(9, 0, 0)") != std::string::npos);
  for (double v : {-0.1, 1.5, std::nan("")}) {
    const auto bad = b.set_coverage(1, 2, 3, 4, v);
    REQUIRE_FALSE(bad.ok());
    CHECK(bad.error().message.find("coverage") != std::string::npos);
    CHECK(bad.error().message.find("(2, 3, 4)") != std::string::npos);
  }
  CHECK_FALSE(b.any());
  LpvPropagator p = make(0.0);
  auto m = LpvMedium::homogeneous({4, 4, 4}, {}, 1.0);
  REQUIRE(m.ok());
  CHECK_FALSE(p.set_face_blocking(LpvFaceBlocking({4, 4, 4})).ok());
}

// The computed transfer matrices: against lpv_propagation.json (both source sides, per face), closed
// forms of the solid angles, the axis permutation, and the tiling of the sphere by the near faces.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "brume/math/constants.hpp"
#include "brume/sslpv/propagation_matrices.hpp"
#include "brume/test/reference_data.hpp"

using namespace brume::sslpv;
using brume::math::kPi;

namespace {

void check_matrix(const Mat4& m, const nlohmann::json& ref, double tol) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      INFO("entry [" << r << "][" << c << "]");
      CHECK(std::fabs(m[r][c] - ref.at(r).at(c).get<double>()) <= tol);
    }
}

// Solid angle of the rectangle [0, a] x [0, b] seen from a point at height d above its corner.
double corner_rectangle(double a, double b, double d) { return std::atan(a * b / (d * std::sqrt(a * a + b * b + d * d))); }

}  // namespace

TEST_CASE("M for the source at -x and at +x matches the reference within 1e-12, signs included", "[null]") {
  const auto ref = brume::test::load_reference("lpv_propagation.json");
  const auto& ms = propagation_matrices();
  check_matrix(ms[static_cast<int>(SourceSide::minus_x)], ref.at("M_source_at_minus_x"), 1e-12);
  check_matrix(ms[static_cast<int>(SourceSide::plus_x)], ref.at("M_source_at_plus_x"), 1e-12);
  // The convention: the source at -x pushes light toward +x, so c11 (along +x) adds to c00.
  CHECK(ms[static_cast<int>(SourceSide::minus_x)][0][3] == Approx(0.2399437800).epsilon(1e-9));
  CHECK(ms[static_cast<int>(SourceSide::plus_x)][0][3] == Approx(-0.2399437800).epsilon(1e-9));
  CHECK(ms[static_cast<int>(SourceSide::minus_x)][3][0] == Approx(0.0368167958).epsilon(1e-9));
  // The paper's printed matrix (upper sign) is the source at +x.
  check_matrix(ms[static_cast<int>(SourceSide::plus_x)], ref.at("paper_matrix_upper_sign"), 6e-4);
}

TEST_CASE("Each face's solid angle, face integrals W and lobe Z match the reference per face", "[null]") {
  const auto ref = brume::test::load_reference("lpv_propagation.json").at("per_face");
  struct Face {
    const char* key;
    Dir3 n;
  };
  const Face faces[] = {{"+x(far)", {1, 0, 0}}, {"+y", {0, 1, 0}}, {"-y", {0, -1, 0}}, {"+z", {0, 0, 1}}, {"-z", {0, 0, -1}}};
  for (const Face& f : faces) {
    INFO(f.key);
    const FaceTransfer t = face_transfer(SourceSide::minus_x, f.n, 48);
    const auto& r = ref.at(f.key);
    CHECK(t.solid_angle == Approx(r.at("solid_angle").get<double>()).epsilon(1e-13));
    for (int k = 0; k < 4; ++k) {
      CHECK(std::fabs(t.w[k] - r.at("W_int_y_over_face").at(k).get<double>()) <= 1e-13);
      CHECK(std::fabs(t.z[k] - r.at("Z_clamped_cos_exact").at(k).get<double>()) <= 1e-13);
    }
    check_matrix(t.m, r.at("M_face"), 1e-13);
  }
}

TEST_CASE("Side and far faces have their closed-form solid angles (0.4234313544367 sr, not 0.42344)", "[null]") {
  // Side face y = 1/2 seen from (-1, 0, 0): x - (-1) in [1/2, 3/2], z in [-1/2, 1/2], height 1/2.
  const double side = 2.0 * (corner_rectangle(1.5, 0.5, 0.5) - corner_rectangle(0.5, 0.5, 0.5));
  // Far face x = 1/2 at distance 3/2, a unit square centred on the axis.
  const double far = 4.0 * corner_rectangle(0.5, 0.5, 1.5);
  const FaceTransfer s = face_transfer(SourceSide::minus_x, {0, 1, 0}, 48);
  const FaceTransfer f = face_transfer(SourceSide::minus_x, {1, 0, 0}, 48);
  CHECK(s.solid_angle == Approx(side).epsilon(1e-14));
  CHECK(std::fabs(s.solid_angle - 0.4234313544367) < 1e-12);
  CHECK(std::fabs(s.solid_angle - 0.42344) > 5e-6);
  CHECK(f.solid_angle == Approx(far).epsilon(1e-14));
  CHECK(f.solid_angle == Approx(4.0 * std::asin(0.1)).epsilon(1e-14));
  // The five faces together subtend what the shared face does from the source centre: 4 pi / 6.
  double total = f.solid_angle;
  for (const Dir3 n : {Dir3{0, 1, 0}, Dir3{0, -1, 0}, Dir3{0, 0, 1}, Dir3{0, 0, -1}})
    total += face_transfer(SourceSide::minus_x, n, 48).solid_angle;
  CHECK(total == Approx(4.0 * kPi / 6.0).epsilon(1e-14));
}

TEST_CASE("The y and z matrices are the x matrix with slot 3 swapped for slot 1 or 2", "[null]") {
  const auto& ms = propagation_matrices();
  const int slot[6] = {3, 3, 1, 1, 2, 2};
  for (int s = 2; s < 6; ++s) {
    // perm maps x-matrix slots to this side's slots.
    int perm[4] = {0, 1, 2, 3};
    perm[3] = slot[s];
    perm[slot[s]] = 3;
    const Mat4& mx = ms[s % 2];  // minus_x for even s, plus_x for odd
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) CHECK(std::fabs(ms[s][perm[r]][perm[c]] - mx[r][c]) < 1e-13);
  }
}

TEST_CASE("The six sides' c00 rows sum to (1, 0, 0, 0): the near faces tile the sphere, flux is conserved", "[null]") {
  const auto& ms = propagation_matrices();
  for (int c = 0; c < 4; ++c) {
    double s = 0.0;
    for (const Mat4& m : ms) s += m[0][c];
    CHECK(s == Approx(c == 0 ? 1.0 : 0.0).margin(1e-14));
  }
}

TEST_CASE("The face rule has converged: order 24 and order 64 agree to 1e-14", "[null]") {
  for (int s = 0; s < kSourceSides; ++s) {
    const Mat4 a = propagation_matrix(static_cast<SourceSide>(s), 24);
    const Mat4 b = propagation_matrix(static_cast<SourceSide>(s), 64);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) CHECK(std::fabs(a[r][c] - b[r][c]) < 1e-14);
  }
}

TEST_CASE("Per step the band-1 total keeps 2 M11_11 + 4 M10_10 = 0.4026 of itself (closed forms of the reference)",
          "[null]") {
  const auto cf = brume::test::load_reference("lpv_propagation.json").at("closed_forms");
  const double expected = 2.0 * cf.at("M11_11").get<double>() + 4.0 * cf.at("M10_10").get<double>();
  const auto& ms = propagation_matrices();
  for (int a = 1; a < 4; ++a) {
    double s = 0.0, from_c00 = 0.0;
    for (const Mat4& m : ms) {
      s += m[a][a];
      from_c00 += m[a][0];
    }
    CHECK(s == Approx(expected).epsilon(1e-12));
    CHECK(std::fabs(from_c00) < 1e-14);
  }
  CHECK(expected == Approx(0.402632).epsilon(1e-5));
}

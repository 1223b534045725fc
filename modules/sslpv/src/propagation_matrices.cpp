// Transfer matrices by Gauss-Legendre integration over each destination face.
#include "brume/sslpv/propagation_matrices.hpp"

#include <cmath>

#include "brume/base/assert.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/gauss_legendre.hpp"

namespace brume::sslpv {
namespace {

Dir3 scale(Dir3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
Dir3 add(Dir3 a, Dir3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
double dot(Dir3 a, Dir3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Two unit tangents of an axis normal (any pair spanning the face).
void axis_tangents(Dir3 n, Dir3& t1, Dir3& t2) {
  if (std::fabs(n.x) > 0.5) {
    t1 = {0, 1, 0};
    t2 = {0, 0, 1};
  } else if (std::fabs(n.y) > 0.5) {
    t1 = {0, 0, 1};
    t2 = {1, 0, 0};
  } else {
    t1 = {1, 0, 0};
    t2 = {0, 1, 0};
  }
}

// Projection of max(0, n.w) on the basis: Gauss-Legendre in mu = n.w on [0, 1] times a uniform rule
// in phi; both are exact for this integrand (polynomial of degree 2 in mu, trigonometric of degree 1).
Sh2 clamped_cosine_by_quadrature(Dir3 n) {
  const math::GaussLegendreRule gl = math::gauss_legendre_rule(8);
  Dir3 t1, t2;
  axis_tangents(n, t1, t2);
  constexpr int kPhi = 16;
  Sh2 z{};
  for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
    const double mu = 0.5 * (gl.nodes[i] + 1.0);
    const double wmu = 0.5 * gl.weights[i];
    const double s = std::sqrt(1.0 - mu * mu);
    for (int j = 0; j < kPhi; ++j) {
      const double phi = (j + 0.5) * math::kTwoPi / kPhi;
      const Dir3 w = add(scale(n, mu), add(scale(t1, s * std::cos(phi)), scale(t2, s * std::sin(phi))));
      const Sh2 y = sh2_basis(w);
      const double weight = wmu * (math::kTwoPi / kPhi) * mu;
      for (int k = 0; k < 4; ++k) z[k] += weight * y[k];
    }
  }
  return z;
}

}  // namespace

Dir3 source_offset(SourceSide s) {
  switch (s) {
    case SourceSide::minus_x: return {-1, 0, 0};
    case SourceSide::plus_x: return {1, 0, 0};
    case SourceSide::minus_y: return {0, -1, 0};
    case SourceSide::plus_y: return {0, 1, 0};
    case SourceSide::minus_z: return {0, 0, -1};
    case SourceSide::plus_z: return {0, 0, 1};
  }
  BRUME_ASSERT(false, "source_offset: not a SourceSide");
  return {};
}

FaceTransfer face_transfer(SourceSide s, Dir3 face_normal, int order) {
  const Dir3 src = source_offset(s);
  BRUME_ASSERT(dot(src, face_normal) < 0.5, "face_transfer: the face shared with the source has no transfer");
  BRUME_ASSERT(order >= 1, "face_transfer: order >= 1");
  const math::GaussLegendreRule gl = math::gauss_legendre_rule(order);
  Dir3 t1, t2;
  axis_tangents(face_normal, t1, t2);
  const Dir3 centre = scale(face_normal, 0.5);
  FaceTransfer f;
  for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
    for (std::size_t j = 0; j < gl.nodes.size(); ++j) {
      const Dir3 p = add(centre, add(scale(t1, 0.5 * gl.nodes[i]), scale(t2, 0.5 * gl.nodes[j])));
      const Dir3 r = add(p, scale(src, -1.0));
      const double len = std::sqrt(dot(r, r));
      // dw = |n.r| dA / |r|^3; dA = du dv with du = dnode / 2 on the unit face.
      const double dw = 0.25 * gl.weights[i] * gl.weights[j] * std::fabs(dot(face_normal, r)) / (len * len * len);
      f.solid_angle += dw;
      const Sh2 y = sh2_basis(scale(r, 1.0 / len));
      for (int k = 0; k < 4; ++k) f.w[k] += dw * y[k];
    }
  }
  f.z = clamped_cosine_by_quadrature(face_normal);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) f.m[r][c] = f.z[r] * f.w[c] / math::kPi;
  return f;
}

Mat4 propagation_matrix(SourceSide s, int order) {
  const Dir3 src = source_offset(s);
  constexpr Dir3 kNormals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  Mat4 m{};
  for (const Dir3& n : kNormals) {
    if (dot(n, src) > 0.5) continue;  // the shared face
    const FaceTransfer f = face_transfer(s, n, order);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[r][c] += f.m[r][c];
  }
  return m;
}

const std::array<Mat4, kSourceSides>& propagation_matrices() {
  static const std::array<Mat4, kSourceSides> kMatrices = [] {
    std::array<Mat4, kSourceSides> a{};
    for (int s = 0; s < kSourceSides; ++s) a[s] = propagation_matrix(static_cast<SourceSide>(s), 48);
    return a;
  }();
  return kMatrices;
}

}  // namespace brume::sslpv

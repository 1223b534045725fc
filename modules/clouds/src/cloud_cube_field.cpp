// The bake-time field of viewing cubes in spherical harmonics, and a segment's source from it.
#include "brume/clouds/cloud_cube_field.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_viewing_cube.hpp"
#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/henyey_greenstein.hpp"
#include "brume/math/gauss_legendre.hpp"

namespace brume::clouds {

namespace {

constexpr int kProjectionSubcells = 8;
constexpr int kProjectionNodes = 6;
constexpr std::size_t kMaxCoefficients = (kMaxCubeFieldBands + 1) * (kMaxCubeFieldBands + 1);

// int_{bin j} Y_k for every bin and every coefficient up to kMaxCubeFieldBands (a prefix serves
// any smaller L: k = l (l + 1) + m orders them by band). On the face plane at distance 1,
// d omega = ds dt / (1 + s^2 + t^2)^{3/2}; the integrand is smooth over a bin, so 8 x 8 subcells of
// 6 x 6 Gauss-Legendre nodes integrate it to rounding.
const std::vector<double>& bin_projection() {
  static const std::vector<double> table = [] {
    std::vector<double> t(kDirectionBins * kMaxCoefficients, 0.0);
    std::array<double, kMaxCoefficients> y{};
    const math::GaussLegendreRule rule = math::gauss_legendre_rule(kProjectionNodes);
    const auto& bins = direction_bins();
    const int n = kProjectionSubcells;
    for (std::size_t j = 0; j < kDirectionBins; ++j) {
      const DirectionBin& b = bins[j];
      const double s0 = equal_angle_boundary(b.s), s1 = equal_angle_boundary(b.s + 1);
      const double t0 = equal_angle_boundary(b.t), t1 = equal_angle_boundary(b.t + 1);
      const double hs = (s1 - s0) / n, ht = (t1 - t0) / n;
      for (int v = 0; v < n; ++v)
        for (int u = 0; u < n; ++u)
          for (std::size_t qv = 0; qv < rule.nodes.size(); ++qv)
            for (std::size_t qu = 0; qu < rule.nodes.size(); ++qu) {
              const double sc = s0 + hs * (u + 0.5 * (rule.nodes[qu] + 1.0));
              const double tc = t0 + ht * (v + 0.5 * (rule.nodes[qv] + 1.0));
              const double r2 = 1.0 + sc * sc + tc * tc;
              const double omega = 0.25 * hs * ht * rule.weights[qu] * rule.weights[qv] / (r2 * std::sqrt(r2));
              real_sh(glm::normalize(cube_face_point(b.face, sc, tc)), kMaxCubeFieldBands, y);
              for (std::size_t k = 0; k < kMaxCoefficients; ++k) t[j * kMaxCoefficients + k] += omega * y[k];
            }
    }
    return t;
  }();
  return table;
}

// h_l / (1 - e^{-D}) = e^{-D} (e^{a D g^l} - 1) / (1 - e^{-D}), by expm1 so that thin segments
// (D -> 0, where it tends to a g^l) keep their precision.
double band_weight_per_scatter(double D, double albedo, double gl) {
  return std::exp(-D) * std::expm1(albedo * D * gl) / -std::expm1(-D);
}

// The trilinear stencil between probe centres at p, clamped at the box (the voxel fields' rule).
struct ProbeStencil {
  std::array<std::size_t, 8> index{};
  std::array<double, 8> weight{};
};

ProbeStencil probe_stencil(const CubeField& field, const glm::dvec3& p) {
  const glm::dvec3 c = (p - field.origin_m) / field.spacing_m - 0.5;
  std::array<std::uint32_t, 3> i0{}, i1{};
  std::array<double, 3> f{};
  for (int a = 0; a < 3; ++a) {
    const auto n = field.size[static_cast<std::size_t>(a)];
    const double x = std::clamp(c[a], 0.0, static_cast<double>(n - 1));
    const auto lo = std::min(static_cast<std::uint32_t>(std::floor(x)), n - 1);
    i0[static_cast<std::size_t>(a)] = lo;
    i1[static_cast<std::size_t>(a)] = std::min(lo + 1, n - 1);
    f[static_cast<std::size_t>(a)] = x - static_cast<double>(lo);
  }
  ProbeStencil st;
  for (int corner = 0; corner < 8; ++corner) {
    std::array<std::uint32_t, 3> q{};
    double w = 1.0;
    for (std::size_t a = 0; a < 3; ++a) {
      const bool hi = ((corner >> a) & 1) != 0;
      q[a] = hi ? i1[a] : i0[a];
      w *= hi ? f[a] : 1.0 - f[a];
    }
    st.index[static_cast<std::size_t>(corner)] = (std::size_t{q[2]} * field.size[1] + q[1]) * field.size[0] + q[0];
    st.weight[static_cast<std::size_t>(corner)] = w;
  }
  return st;
}

}  // namespace

Status validate(const CubeFieldSettings& s) {
  if (s.probe_stride < 1 || s.probe_stride > 32)
    return make_error(code(CloudsErrc::invalid_settings), "cube field: probe_stride: {} (must be in 1..32)", s.probe_stride);
  if (s.cube_subcells < 1 || s.cube_subcells > 16)
    return make_error(code(CloudsErrc::invalid_settings), "cube field: cube_subcells: {} (must be in 1..16)", s.cube_subcells);
  if (s.bands < 0 || s.bands > kMaxCubeFieldBands)
    return make_error(code(CloudsErrc::invalid_settings), "cube field: bands: {} (must be in 0..{})", s.bands, kMaxCubeFieldBands);
  return {};
}

void real_sh(const glm::dvec3& w, int bands, std::span<double> out) {
  // Y_lm = K_lm P_l^m(z) {cos, sin}(m phi) with (1 - z^2)^{m/2} {cos, sin}(m phi) = {Re, Im} (x + i y)^m,
  // so only the polynomial part Q_l^m of P_l^m is recurred: Q_m^m = (2m - 1)!!, Q_{m+1}^m = (2m + 1) z Q_m^m,
  // (l - m) Q_l^m = (2l - 1) z Q_{l-1}^m - (l + m - 1) Q_{l-2}^m.
  double cm = 1.0, sm = 0.0, qmm = 1.0;
  for (int m = 0; m <= bands; ++m) {
    if (m > 0) {
      const double c = cm * w.x - sm * w.y;
      sm = cm * w.y + sm * w.x;
      cm = c;
      qmm *= 2.0 * m - 1.0;
    }
    double q_prev = 0.0, q = qmm;
    for (int l = m; l <= bands; ++l) {
      if (l == m + 1) {
        q_prev = q;
        q = (2.0 * m + 1.0) * w.z * qmm;
      } else if (l > m + 1) {
        const double next = ((2.0 * l - 1.0) * w.z * q - (l + m - 1.0) * q_prev) / (l - m);
        q_prev = q;
        q = next;
      }
      // K_lm = sqrt((2l + 1) / (4 pi) (l - m)! / (l + m)!)
      double ratio = 1.0;
      for (int k = l - m + 1; k <= l + m; ++k) ratio /= k;
      const double K = std::sqrt((2.0 * l + 1.0) / (4.0 * std::numbers::pi) * ratio);
      const auto at = static_cast<std::size_t>(l * (l + 1));
      if (m == 0) {
        out[at] = K * q;
      } else {
        out[at + static_cast<std::size_t>(m)] = std::numbers::sqrt2 * K * q * cm;
        out[at - static_cast<std::size_t>(m)] = std::numbers::sqrt2 * K * q * sm;
      }
    }
  }
}

std::vector<double> project_cube(const ViewingCube& cube, int bands) {
  const std::size_t n = static_cast<std::size_t>((bands + 1) * (bands + 1));
  const std::vector<double>& t = bin_projection();
  std::vector<double> c(n, 0.0);
  for (std::size_t j = 0; j < kDirectionBins; ++j)
    for (std::size_t k = 0; k < n; ++k) c[k] += cube.radiance[j] * t[j * kMaxCoefficients + k];
  return c;
}

double cube_part_per_scatter(std::span<const double> c, int bands, double D, double albedo, double g, const glm::dvec3& travel) {
  std::array<double, kMaxCoefficients> y{};
  real_sh(travel, bands, y);
  double sum = 0.0, gl = 1.0;
  for (int l = 0; l <= bands; ++l) {
    double band = 0.0;
    for (int m = -l; m <= l; ++m) {
      const auto k = static_cast<std::size_t>(l * (l + 1) + m);
      band += c[k] * y[k];
    }
    sum += band_weight_per_scatter(D, albedo, gl) * band;
    gl *= g;
  }
  return sum;
}

Result<CubeField> build_cube_field(const GatherFields& f, std::span<const CloudLighting> lighting, const GatherSettings& gather,
                                   const CubeFieldSettings& s, const jobs::ParallelFor& parallel) {
  BRUME_TRY(validate(s));
  BRUME_TRY(validate(gather));
  if (f.medium == nullptr) return make_error(code(CloudsErrc::invalid_settings), "cube field: the gather fields have no medium");
  if (lighting.size() < f.channel_count)
    return make_error(code(CloudsErrc::invalid_settings), "cube field: {} lightings for {} channels", lighting.size(), f.channel_count);
  const auto start = std::chrono::steady_clock::now();
  const CloudMedium& m = *f.medium;
  CubeField field;
  field.bands = s.bands;
  field.origin_m = m.origin_m;
  auto stride = static_cast<std::uint32_t>(s.probe_stride);
  const auto lattice = [&](std::uint32_t st) {
    for (std::size_t a = 0; a < 3; ++a) field.size[a] = (m.size[a] + st - 1) / st;
    return field.probe_count();
  };
  while (lattice(stride) > s.max_probes && s.max_probes > 0) ++stride;
  field.stride = stride;
  field.spacing_m = m.extent_m() / glm::dvec3(field.size[0], field.size[1], field.size[2]);
  const std::size_t nk = field.coefficient_count();
  field.coefficients.assign(field.probe_count() * nk * 3, 0.0f);

  // Thin voxels (kappa > 0, low-density weight > 0) mark the probes whose support they touch.
  const double h_min = std::min({m.spacing_m.x, m.spacing_m.y, m.spacing_m.z});
  std::vector<std::uint8_t> needed(field.probe_count(), 0);
  for (std::uint32_t z = 0; z < m.size[2]; ++z)
    for (std::uint32_t y = 0; y < m.size[1]; ++y)
      for (std::uint32_t x = 0; x < m.size[0]; ++x) {
        const double kappa = m.extinction[m.index(x, y, z)];
        if (kappa <= 0.0 || low_density_weight(gather, kappa * h_min) <= 0.0) continue;
        // Probes q with |q - voxel box| < one probe spacing per axis: q's centre within the voxel
        // widened by a spacing.
        std::array<std::uint32_t, 3> lo{}, hi{};
        const std::uint32_t v[3] = {x, y, z};
        for (std::size_t a = 0; a < 3; ++a) {
          const double v0 = m.spacing_m[static_cast<int>(a)] * v[a], v1 = v0 + m.spacing_m[static_cast<int>(a)];
          const double sp = field.spacing_m[static_cast<int>(a)];
          // Probe centre (p + 0.5) sp inside (v0 - sp, v1 + sp).
          const double p0 = std::ceil((v0 - sp) / sp - 0.5), p1 = std::floor((v1 + sp) / sp - 0.5);
          lo[a] = static_cast<std::uint32_t>(std::max(0.0, p0));
          hi[a] = static_cast<std::uint32_t>(std::clamp(p1, 0.0, static_cast<double>(field.size[a] - 1)));
        }
        for (std::uint32_t pz = lo[2]; pz <= hi[2]; ++pz)
          for (std::uint32_t py = lo[1]; py <= hi[1]; ++py)
            for (std::uint32_t px = lo[0]; px <= hi[0]; ++px)
              needed[(std::size_t{pz} * field.size[1] + py) * field.size[0] + px] = 1;
      }
  std::vector<std::uint32_t> probes;
  for (std::size_t i = 0; i < needed.size(); ++i)
    if (needed[i]) probes.push_back(static_cast<std::uint32_t>(i));
  field.probes_rendered = probes.size();

  ViewingCubeSettings cs;
  cs.subcells = s.cube_subcells;
  cs.gather = gather;
  cs.gather.low_density = false;
  cs.gather.sky_background = true;
  std::atomic<bool> failed{false};
  parallel(static_cast<std::uint32_t>(probes.size()), 1, [&](std::uint32_t i0, std::uint32_t i1) {
    for (std::uint32_t i = i0; i < i1; ++i) {
      const std::uint32_t p = probes[i];
      const std::uint32_t px = p % field.size[0], py = (p / field.size[0]) % field.size[1], pz = p / (field.size[0] * field.size[1]);
      const glm::dvec3 centre = field.origin_m + (glm::dvec3(px, py, pz) + 0.5) * field.spacing_m;
      auto cubes = render_viewing_cube_channels(f, lighting, centre, cs);
      if (!cubes.ok()) {
        failed.store(true);
        return;
      }
      for (std::uint32_t c = 0; c < f.channel_count; ++c) {
        const std::vector<double> coef = project_cube((*cubes)[c], s.bands);
        for (std::size_t k = 0; k < nk; ++k) field.coefficients[(std::size_t{p} * nk + k) * 3 + c] = static_cast<float>(coef[k]);
      }
    }
  });
  if (failed.load()) return make_error(code(CloudsErrc::invalid_settings), "cube field: a probe's viewing cube failed");
  field.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return field;
}

std::vector<double> field_coefficients_at(const CubeField& field, std::uint32_t channel, const glm::dvec3& p) {
  const std::size_t nk = field.coefficient_count();
  std::vector<double> c(nk, 0.0);
  if (field.empty()) return c;
  const ProbeStencil st = probe_stencil(field, p);
  for (std::size_t corner = 0; corner < 8; ++corner) {
    const double w = st.weight[corner];
    if (w == 0.0) continue;
    const float* src = &field.coefficients[st.index[corner] * nk * 3];
    for (std::size_t k = 0; k < nk; ++k) c[k] += w * static_cast<double>(src[k * 3 + channel]);
  }
  return c;
}

SegmentSource field_segment_source(const CubeField& field, const GatherFields& f, const LowDensitySegment& seg,
                                   const glm::dvec3& dir) {
  SegmentSource out{};
  const CloudMedium& m = *f.medium;
  const double D = seg.optical_depth;
  const std::size_t orders = low_density_orders(D);
  if (orders == 0 || field.empty()) return out;
  const glm::dvec3 travel = -dir;
  const double mu = std::clamp(glm::dot(f.sun_travel, travel), -1.0, 1.0);
  // sum_{i=2..orders} q_i a^i p_{g^i}(mu) / (1 - e^{-D}); q_i by q_{i-1} D / i from q_1 = e^{-D} D.
  double sun_orders = 0.0, q = std::exp(-D) * D, ai = m.albedo;
  for (std::size_t i = 2; i <= orders; ++i) {
    q *= D / static_cast<double>(i);
    ai *= m.albedo;
    sun_orders += q * ai * hg_phase(std::pow(m.g, static_cast<double>(i)), mu);
  }
  sun_orders /= -std::expm1(-D);
  const double Ts = sun_transmittance_at(f, seg.centre);
  for (std::uint32_t c = 0; c < f.channel_count; ++c) {
    const std::vector<double> coef = field_coefficients_at(field, c, seg.centre);
    const double cube = std::max(0.0, cube_part_per_scatter(coef, field.bands, D, m.albedo, m.g, travel));
    out[c] = cube + sun_orders * f.channels[c].sun_irradiance * Ts;
  }
  return out;
}

std::array<std::uint32_t, 3> cube_field_texture_size(const CubeField& field) {
  if (field.empty()) return {1, 1, 1};
  return {field.size[0] * static_cast<std::uint32_t>(field.coefficient_count()), field.size[1], field.size[2]};
}

std::vector<float> cube_field_texels(const CubeField& field) {
  const auto ts = cube_field_texture_size(field);
  std::vector<float> t(std::size_t{ts[0]} * ts[1] * ts[2] * 4, 0.0f);
  if (field.empty()) return t;
  const std::size_t nk = field.coefficient_count();
  for (std::uint32_t z = 0; z < field.size[2]; ++z)
    for (std::uint32_t y = 0; y < field.size[1]; ++y)
      for (std::uint32_t x = 0; x < field.size[0]; ++x) {
        const std::size_t p = (std::size_t{z} * field.size[1] + y) * field.size[0] + x;
        for (std::size_t k = 0; k < nk; ++k) {
          const std::size_t tx = k * field.size[0] + x;
          float* dst = &t[((std::size_t{z} * ts[1] + y) * ts[0] + tx) * 4];
          for (std::size_t c = 0; c < 3; ++c) dst[c] = field.coefficients[(p * nk + k) * 3 + c];
        }
      }
  return t;
}

}  // namespace brume::clouds

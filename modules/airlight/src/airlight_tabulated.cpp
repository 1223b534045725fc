// Tabulated airlight in float (the shader's arithmetic), with the well-conditioned fallback.
#include "brume/airlight/airlight_tabulated.hpp"

#include <algorithm>
#include <cmath>

#include "brume/base/assert.hpp"

namespace brume::airlight {

namespace {
constexpr float kPiF = 3.14159265358979f;
// e^{x} overflows float near x = 88; past 80 the fallback (which never exponentiates upward) runs.
constexpr float kMaxExponent = 80.0f;
// 16-point Gauss–Legendre, positive half (the rule is symmetric); the same literals as airlight_math.glsl.
constexpr std::array<float, 8> kGlNode = {0.0950125098f, 0.281603551f, 0.458016778f, 0.617876244f,
                                          0.755404408f,  0.865631202f, 0.944575023f, 0.989400935f};
constexpr std::array<float, 8> kGlWeight = {0.18945061f,  0.182603415f, 0.169156519f, 0.149595989f,
                                            0.124628971f, 0.0951585117f, 0.0622535239f, 0.0271524594f};

static_assert(kGlNode.size() * 2 == BRUME_AIRLIGHT_FALLBACK_NODES, "fallback rule size differs from the constant");

// h_axis_s in float (the shader's airlight_h_row), operation for operation.
float h_row(float b) {
  const float k = static_cast<float>(BRUME_AIRLIGHT_H_ROW_GRADING);
  const float x = 2.0f * std::min(b, 1.0f - b);
  const float y = 0.5f * x * (1.0f + k) / (1.0f + k * x);
  return b <= 0.5f ? y : 1.0f - y;
}

// Lengths a float cannot hold (or that are physically infinite) take the D = ∞ branch.
bool is_infinite_length(double length) { return !(length < BRUME_AIRLIGHT_INF_LENGTH); }

float phase_float(const AirlightPhase& ph, const PhaseWeights& pw, float mu) {
  if (pw.exact) {
    const float g = static_cast<float>(ph.g);
    const float d = 1.0f + g * g - 2.0f * g * mu;
    return (1.0f - g * g) * 0.0795774715f / (d * std::sqrt(d));
  }
  float p_prev = 1.0f, p = mu;
  float sum = pw.w[0] + pw.w[1] * mu;
  for (int k = 1; k < kLegendreChannels - 1; ++k) {
    const float next = ((2.0f * static_cast<float>(k) + 1.0f) * mu * p - static_cast<float>(k) * p_prev) /
                       static_cast<float>(k + 1);
    p_prev = p;
    p = next;
    sum += pw.w[static_cast<std::size_t>(k + 1)] * p;
  }
  return 0.0795774715f * sum;
}

// airlight_fallback() in float, operation for operation as airlight_math.glsl's airlight_fallback.
float fallback_float(const AirlightPhase& ph, const PhaseWeights& pw, float h, float t, float kt, double length,
                     float intensity) {
  const float r = std::sqrt(h * h + t * t);
  const float c1 = kt * h;
  const float w0 = t > 0.0f ? h / (r + t) : (r - t) / h;
  const bool inf_ray = is_infinite_length(length);
  const float ray_len = inf_ray ? 0.0f : static_cast<float>(length);
  float c1_dw = 1e30f;
  float dtheta = std::atan2(h, -t);
  if (!inf_ray) {
    const float dt = ray_len - t;
    const float d_end = std::sqrt(h * h + dt * dt);
    c1_dw = kt * (d_end + ray_len - r);
    dtheta = std::atan2(h * ray_len, h * h - t * dt);
  }
  const float pre = 2.0f * intensity * kt * std::exp(-kt * r) / h;
  float sum = 0.0f;
  const bool weak_decay = c1_dw < static_cast<float>(BRUME_AIRLIGHT_FALLBACK_EXPMAP) ||
                          c1 * (1.0f + w0) < static_cast<float>(BRUME_AIRLIGHT_FALLBACK_EXPSCALE);
  const float abs_g = std::abs(static_cast<float>(ph.g));
  if (weak_decay && pw.exact && abs_g >= static_cast<float>(BRUME_AIRLIGHT_FALLBACK_PEAK_G)) {
    // δ = distance in θ from the phase peak (θ = 0 for g > 0, π for g < 0) at the eye and at the ray's
    // end, each from its own atan (no π − θ cancellation); monotone along the ray.
    const bool back = ph.g < 0.0;
    const float delta_a = 2.0f * (back ? std::atan2(1.0f, w0) : std::atan(w0));  // π − θ0 = 2 atan(1 / tan ξ0)
    float delta_b = back ? 0.0f : kPiF;
    if (!inf_ray) {
      const float dt = ray_len - t;
      const float d_end = std::sqrt(h * h + dt * dt);
      // π − θd = 2 atan(h / (d_end + dt)) = 2 atan((d_end − dt) / h).
      const float back_d = dt > 0.0f ? 2.0f * std::atan2(h, d_end + dt) : 2.0f * std::atan2(d_end - dt, h);
      delta_b = back ? back_d : kPiF - back_d;
    }
    if (std::min(delta_a, delta_b) < static_cast<float>(BRUME_AIRLIGHT_FALLBACK_PEAK_REACH)) {
      // The double airlight_fallback's map δ = w tan z about the phase peak (its comment derives it).
      const float width = (1.0f - abs_g) / std::sqrt(abs_g);
      const float z_a = std::atan(delta_a / width);
      // z_b − z_a = atan(w (δ_b − δ_a) / (w² + δ_a δ_b)), δ_b − δ_a = ∓(θd − θ0): a short ray keeps its digits.
      const float dz = std::atan2(width * (back ? -dtheta : dtheta), width * width + delta_a * delta_b);
      const float cos_za = std::cos(z_a);
      const float cos_xi0 = back ? std::sin(0.5f * delta_a) : std::cos(0.5f * delta_a);
      const float one_m_g = 1.0f - abs_g;
      for (int i = 0; i < 16; ++i) {
        const float x = i < 8 ? -kGlNode[static_cast<std::size_t>(7 - i)] : kGlNode[static_cast<std::size_t>(i - 8)];
        const float wgt = i < 8 ? kGlWeight[static_cast<std::size_t>(7 - i)] : kGlWeight[static_cast<std::size_t>(i - 8)];
        const float z_off = 0.5f * dz * (x + 1.0f);
        const float z = z_a + z_off;
        const float cos_z = std::cos(z);
        const float delta = width * std::sin(z) / cos_z;
        // ξ − ξ0 = ±(δ − δ_a)/2, tan z − tan z_a = sin(z − z_a)/(cos z cos z_a).
        const float off = 0.5f * width * std::sin(back ? -z_off : z_off) / (cos_z * cos_za);
        const float sh = std::sin(0.5f * delta);
        const float cos_xi = back ? sh : std::cos(0.5f * delta);
        const float dtan = std::sin(off) / std::max(cos_xi * cos_xi0, 1e-30f);
        const float d = one_m_g * one_m_g + 4.0f * abs_g * sh * sh;
        const float p = (1.0f - abs_g * abs_g) * 0.0795774715f / (d * std::sqrt(d));
        sum += 0.5f * wgt * (0.5f * width / (cos_z * cos_z)) * std::exp(-c1 * dtan) * p;
      }
      return std::max(0.0f, pre * std::abs(dz) * sum);
    }
  }
  if (weak_decay) {
    const float xi0 = std::atan(w0);
    const float cos_xi0 = std::cos(xi0);
    const float dxi = 0.5f * dtheta;
    for (int i = 0; i < 16; ++i) {
      const float x = i < 8 ? -kGlNode[static_cast<std::size_t>(7 - i)] : kGlNode[static_cast<std::size_t>(i - 8)];
      const float wgt = i < 8 ? kGlWeight[static_cast<std::size_t>(7 - i)] : kGlWeight[static_cast<std::size_t>(i - 8)];
      const float off = 0.5f * dxi * (x + 1.0f);
      const float cos_xi = std::cos(xi0 + off);
      const float dtan = std::sin(off) / std::max(cos_xi * cos_xi0, 1e-30f);
      // cos 2ξ = 2 cos²ξ − 1: one cosine per node serves the exponent and the phase.
      sum += 0.5f * wgt * std::exp(-c1 * dtan) * phase_float(ph, pw, 2.0f * cos_xi * cos_xi - 1.0f);
    }
    return std::max(0.0f, pre * dxi * sum);
  }
  const float mass = c1_dw > 80.0f ? 1.0f : 1.0f - std::exp(-c1_dw);
  for (int i = 0; i < 16; ++i) {
    const float x = i < 8 ? -kGlNode[static_cast<std::size_t>(7 - i)] : kGlNode[static_cast<std::size_t>(i - 8)];
    const float wgt = i < 8 ? kGlWeight[static_cast<std::size_t>(7 - i)] : kGlWeight[static_cast<std::size_t>(i - 8)];
    const float s = 0.5f * (x + 1.0f);
    const float w = w0 - std::log(1.0f - s * mass) / c1;
    const float mu = (1.0f - w * w) / (1.0f + w * w);
    sum += 0.5f * wgt * phase_float(ph, pw, mu) / (1.0f + w * w);
  }
  return std::max(0.0f, pre * (mass / c1) * sum);
}

}  // namespace

PhaseWeights phase_weights(const AirlightPhase& phase) {
  PhaseWeights pw;
  if (phase.mode == PhaseMode::kExact) {
    pw.exact = true;
    pw.w[0] = 1.0f;
    return pw;
  }
  double gk = 1.0;
  for (int k = 0; k <= phase.order && k < kLegendreChannels; ++k) {
    pw.w[static_cast<std::size_t>(k)] = static_cast<float>((2.0 * k + 1.0) * gk);
    gk *= phase.g;
  }
  return pw;
}

RayGeometryF ray_geometry(const AirlightRay& ray) {
  RayGeometryF g;
  const float gamma = std::clamp(static_cast<float>(ray.gamma), 0.0f, kPiF);
  const float dsv = static_cast<float>(ray.dsv);
  g.h = std::max(dsv * std::sin(gamma), static_cast<float>(BRUME_AIRLIGHT_MIN_DISTANCE));
  g.t = dsv * std::cos(gamma);
  const float r = std::sqrt(g.h * g.h + g.t * g.t);
  // tan ξ0 = tan(γ/2) = (r − t)/h, written without cancellation on either side of γ = π/2.
  g.num0 = g.t > 0.0f ? g.h * g.h : r - g.t;
  g.den0 = g.t > 0.0f ? g.h * (r + g.t) : g.h;
  g.length = ray.length;
  g.infinite = is_infinite_length(ray.length);
  if (!g.infinite) {
    // tan ξd = (d_end + (D − t))/h, d_end = distance from the ray's end to the light.
    const float dt = static_cast<float>(ray.length) - g.t;
    const float d_end = std::sqrt(g.h * g.h + dt * dt);
    g.numd = dt > 0.0f ? d_end + dt : g.h * g.h;
    g.dend = dt > 0.0f ? g.h : g.h * (d_end - dt);
  }
  return g;
}

HLookup h_lookup(const RayGeometryF& g, float kt) {
  HLookup l;
  l.h = g.h;
  l.t = g.t;
  l.u = kt * l.h;
  l.a = std::sqrt(l.u / (1.0f + l.u));  // h_axis_a
  l.b0 = h_row(std::atan2((1.0f + l.u) * g.num0, g.den0) * (2.0f / kPiF));
  l.bd = g.infinite ? 1.0f : h_row(std::atan2((1.0f + l.u) * g.numd, g.dend) * (2.0f / kPiF));
  return l;
}

HLookup h_lookup(const AirlightRay& ray) { return h_lookup(ray_geometry(ray), static_cast<float>(ray.kt)); }

float airlight_tabulated(const AirlightRay& ray, const AirlightPhase& phase, const HTable& table,
                         bool* used_fallback) {
  if (used_fallback) *used_fallback = false;
  if (!(ray.kt > 0.0) || !(ray.length > 0.0) || !(ray.intensity > 0.0)) return 0.0f;
  return airlight_tabulated(ray_geometry(ray), static_cast<float>(ray.kt), static_cast<float>(ray.intensity), phase,
                            phase_weights(phase), table, used_fallback);
}

float airlight_tabulated(const RayGeometryF& g, float kt, float intensity, const AirlightPhase& phase,
                         const PhaseWeights& pw, const HTable& table, bool* used_fallback) {
  if (used_fallback) *used_fallback = false;
  if (!(kt > 0.0f) || !(g.length > 0.0) || !(intensity > 0.0f)) return 0.0f;
  BRUME_ASSERT(pw.exact == (table.channels == 2), "table does not match the phase mode");
  const HLookup l = h_lookup(g, kt);
  std::array<float, kLegendreChannels> g0{}, gd{};
  sample_h_table(table, l.a, l.b0, g0);
  sample_h_table(table, l.a, l.bd, gd);
  const float exponent = -kt * l.t;
  const std::size_t iso = pw.exact ? 1 : 0;
  const float ratio = (gd[iso] - g0[iso]) / std::max(gd[iso], 1e-30f);
  if (ratio < static_cast<float>(BRUME_AIRLIGHT_CANCEL_RATIO) || exponent > kMaxExponent) {
    if (used_fallback) *used_fallback = true;
    return fallback_float(phase, pw, l.h, l.t, kt, g.length, intensity);
  }
  float sum = 0.0f;
  for (int c = 0; c < (pw.exact ? 1 : table.channels); ++c) {
    const auto uc = static_cast<std::size_t>(c);
    sum += pw.w[uc] * (gd[uc] - g0[uc]);
  }
  const float c0 = kt * intensity * std::exp(exponent) / l.h;
  return std::max(0.0f, c0 / (1.0f + l.u) * sum);
}

}  // namespace brume::airlight

// Direct and airlight surface radiance; the tabulated path un-scales J̃ = (1+T) e^{T} J.
#include "brume/airlight/surface_radiance.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "airlight_constants.h"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/base/assert.hpp"
#include "brume/math/constants.hpp"

namespace brume::airlight {

namespace {
double clamped_dsp(double dsp) { return std::max(dsp, BRUME_AIRLIGHT_MIN_DISTANCE); }
double angle_of(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }
}  // namespace

double surface_direct(const SurfaceSample& s, double kt, double intensity) {
  const double d = clamped_dsp(s.dsp);
  const double cs = std::max(0.0, s.cos_theta_s);
  const double cr = std::max(0.0, s.cos_theta_r);
  return intensity * std::exp(-kt * d) / (d * d) * (s.kd * cs + s.ks * std::pow(cr, s.n));
}

double surface_airlight_exact(const SurfaceSample& s, double kt, double intensity, const AirlightPhase& phase) {
  if (!(kt > 0.0) || !(intensity > 0.0)) return 0.0;
  const double d = clamped_dsp(s.dsp);
  const double T = kt * d;
  const bool exact = phase.mode == PhaseMode::kExact;
  const PhaseWeights pw = phase_weights(phase);
  std::array<double, kLegendreChannels> jd{}, js{};
  double sum = 0.0;
  const std::size_t nch = exact ? 1 : kLegendreChannels;
  if (s.kd != 0.0) {
    j_function_exact(T, angle_of(s.cos_theta_s), 1.0, exact, phase.g, jd);
    for (std::size_t c = 0; c < nch; ++c) sum += s.kd * pw.w[c] * jd[c];
  }
  if (s.ks != 0.0) {
    j_function_exact(T, angle_of(s.cos_theta_r), s.n, exact, phase.g, js);
    for (std::size_t c = 0; c < nch; ++c) sum += s.ks * pw.w[c] * js[c];
  }
  return std::max(0.0, intensity * kt / d * sum);
}

SurfaceGeometryF surface_geometry(const SurfaceSample& s) {
  SurfaceGeometryF g;
  constexpr float kInvPi = static_cast<float>(1.0 / math::kPi);
  g.d = static_cast<float>(clamped_dsp(s.dsp));
  g.cos_s = std::clamp(static_cast<float>(s.cos_theta_s), -1.0f, 1.0f);
  g.cos_r = std::clamp(static_cast<float>(s.cos_theta_r), -1.0f, 1.0f);
  g.b_s = std::acos(g.cos_s) * kInvPi;
  g.b_r = std::acos(g.cos_r) * kInvPi;
  const float n = std::max(1.0f, static_cast<float>(s.n));
  g.layer = static_cast<float>(BRUME_AIRLIGHT_J_LAYERS_PER_OCTAVE) * std::log2(n);
  // Layers hold (n + 1) J̃: J^n ~ 2π/(n+1) at T → 0, so the scaled value is nearly flat in log2 n.
  g.inv_n1 = 1.0f / (n + 1.0f);
  return g;
}

std::array<float, 2> surface_airlight_terms(const SurfaceGeometryF& g, float kt, float intensity,
                                            const PhaseWeights& pw, const JTable& table) {
  if (!(kt > 0.0f) || !(intensity > 0.0f)) return {0.0f, 0.0f};
  BRUME_ASSERT(pw.exact == (table.channels == 1), "J table does not match the phase mode");
  const float T = kt * g.d;
  const float a = std::sqrt(std::min(T, static_cast<float>(kJTableMaxT)) / static_cast<float>(kJTableMaxT));
  std::array<float, kLegendreChannels> jd{}, js{};
  sample_j_table(table, a, g.b_s, 0.0f, jd);
  sample_j_table(table, a, g.b_r, g.layer, js);
  float sum_d = 0.0f, sum_s = 0.0f;
  for (int c = 0; c < table.channels; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    sum_d += pw.w[uc] * jd[uc];
    sum_s += pw.w[uc] * js[uc];
  }
  // J = J̃ e^{−T} / S(T, θ); beyond T_max the stored J̃(T_max) is used (README: limits).
  const float pre = intensity * kt / g.d * std::exp(-T);
  return {pre * (0.5f * sum_d) / j_table_scale(T, g.cos_s), pre * (g.inv_n1 * sum_s) / j_table_scale(T, g.cos_r)};
}

float surface_airlight_tabulated(const SurfaceSample& s, double kt, double intensity, const AirlightPhase& phase,
                                 const JTable& table) {
  if (!(kt > 0.0) || !(intensity > 0.0)) return 0.0f;
  BRUME_ASSERT((phase.mode == PhaseMode::kExact) == (table.channels == 1), "J table does not match the phase mode");
  const auto t = surface_airlight_terms(surface_geometry(s), static_cast<float>(kt), static_cast<float>(intensity),
                                        phase_weights(phase), table);
  return std::max(0.0f, static_cast<float>(s.kd) * t[0] + static_cast<float>(s.ks) * t[1]);
}

}  // namespace brume::airlight

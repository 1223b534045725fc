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

float surface_airlight_tabulated(const SurfaceSample& s, double kt, double intensity, const AirlightPhase& phase,
                                 const JTable& table) {
  if (!(kt > 0.0) || !(intensity > 0.0)) return 0.0f;
  BRUME_ASSERT((phase.mode == PhaseMode::kExact) == (table.channels == 1), "J table does not match the phase mode");
  const PhaseWeights pw = phase_weights(phase);
  const float d = static_cast<float>(clamped_dsp(s.dsp));
  const float T = static_cast<float>(kt) * d;
  const float a = std::sqrt(std::min(T, static_cast<float>(kJTableMaxT)) / static_cast<float>(kJTableMaxT));
  constexpr float kInvPi = static_cast<float>(1.0 / math::kPi);
  const float cs = std::clamp(static_cast<float>(s.cos_theta_s), -1.0f, 1.0f);
  const float cr = std::clamp(static_cast<float>(s.cos_theta_r), -1.0f, 1.0f);
  std::array<float, kLegendreChannels> jd{}, js{};
  sample_j_table(table, a, std::acos(cs) * kInvPi, 0.0f, jd);
  sample_j_table(table, a, std::acos(cr) * kInvPi,
                 static_cast<float>(BRUME_AIRLIGHT_J_LAYERS_PER_OCTAVE) * std::log2(std::max(1.0f, static_cast<float>(s.n))), js);
  // Layers hold (n + 1) J̃: J^n ~ 2π/(n+1) at T → 0, so the scaled value is nearly flat in log2 n.
  const float inv_n1 = 1.0f / (std::max(1.0f, static_cast<float>(s.n)) + 1.0f);
  float sum_d = 0.0f, sum_s = 0.0f;
  for (int c = 0; c < table.channels; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    sum_d += pw.w[uc] * jd[uc];
    sum_s += pw.w[uc] * js[uc];
  }
  // J = J̃ e^{−T} / S(T, θ); beyond T_max the stored J̃(T_max) is used (README: limits).
  const float sum = static_cast<float>(s.kd) * 0.5f * sum_d / j_table_scale(T, cs) +
                    static_cast<float>(s.ks) * inv_n1 * sum_s / j_table_scale(T, cr);
  return std::max(0.0f, static_cast<float>(intensity) * static_cast<float>(kt) / d * sum * std::exp(-T));
}

}  // namespace brume::airlight

// ParticipatingMedium: homogeneous fog or smoke, globally or inside an axis-aligned box (metres).
#pragma once

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::scene {

// How the Henyey-Greenstein phase function is evaluated: truncated Legendre series (what the
// airlight and SSLPV techniques tabulate) or the closed form.
enum class PhaseMode { legendre, exact };

struct ParticipatingMedium {
  glm::vec3 extinction_per_m{0.0f};  // kappa_t per RGB channel, 1/m; 0 = clear air
  glm::vec3 albedo{1.0f};            // sigma_s / kappa_t per channel, in [0, 1]
  float g = 0.0f;                    // Henyey-Greenstein asymmetry, in (-1, 1)
  PhaseMode phase_mode = PhaseMode::legendre;
  // Highest Legendre term kept. 7, not the paper's 3: against exact HG the rms airlight error at
  // g = 0.5 is 5.7% for N = 3 and 0.27% for N = 7, and N = 3 goes negative for g > 0.46
  // (docs/airlight/legendre_error.md). The airlight tables hold orders up to 7.
  int legendre_order = 7;
  bool bounded = false;              // false: fills all space (bounds ignored)
  glm::vec3 bounds_min_m{0.0f};
  glm::vec3 bounds_max_m{0.0f};
};

inline constexpr int kMaxLegendreOrder = 15;

// kappa_t finite and >= 0, albedo in [0,1], |g| < 1, order in range, bounds ordered when bounded.
[[nodiscard]] Status validate(const ParticipatingMedium& m);

}  // namespace brume::scene

// Parameters of the analytic airlight model (phase mode, order, table sizes) and their validation.
//
// The ECS components (ParticipatingMedium, PointLight) live in engine/scene; they call
// validate_medium_params / validate_point_light so both report the same field names and values.
#pragma once

#include <array>
#include <string_view>

#include "brume/base/error.hpp"

namespace brume::airlight {

// `legendre`: g enters only through the weights (2k+1) g^k, so it changes per frame at no cost.
// `exact`: H tables built for one HG g; exact phase, but a new g means rebuilding the table.
enum class PhaseMode { kLegendre, kExact };

// Default Legendre order: see docs/airlight/legendre_error.md for the measured error per order.
inline constexpr int kDefaultLegendreOrder = 7;

struct AirlightPhase {
  PhaseMode mode = PhaseMode::kLegendre;
  double g = 0.0;                     // HG asymmetry, (-1, 1)
  int order = kDefaultLegendreOrder;  // Legendre order N (N+1 terms), 0..kMaxOrder; legendre mode only
};

// Sizes of the scene-independent tables (defaults: the measured choices in airlight_constants.h).
struct AirlightTablesDesc {
  int h_size_a = 512, h_size_b = 512;               // H: a = u/(1+u), b = (2/π) atan((1+u) tan ξ)
  int j_size_a = 64, j_size_b = 64, j_layers = 17;  // J: a = sqrt(T/T_max), b = θ/(π/2), half-octaves in n
  bool legendre = true;                             // H_0..H_7 and J_0..J_7 (g changes per frame)
  bool exact = false;                               // HG tables for exact_g (a new g needs a rebuild)
  double exact_g = 0.0;
};

// Error codes of this module's validation (stable: tests assert them).
enum AirlightErrorCode : int {
  kErrBadExtinction = 5001,
  kErrBadAsymmetry = 5002,
  kErrBadAlbedo = 5003,
  kErrBadIntensity = 5004,
  kErrBadOrder = 5005,
};

// κt per channel (1/m) finite and >= 0, g finite in (-1, 1), albedo finite in [0, 1].
// `component` prefixes the message, e.g. "ParticipatingMedium".
[[nodiscard]] Status validate_medium_params(const std::array<double, 3>& kt_rgb, double g, double albedo = 1.0,
                                            std::string_view component = "ParticipatingMedium");
// Intensity per channel (W/sr) finite and >= 0.
[[nodiscard]] Status validate_point_light(const std::array<double, 3>& intensity_rgb,
                                          std::string_view component = "PointLight");
// g as above, and order in 0..BRUME_AIRLIGHT_MAX_ORDER for legendre mode.
[[nodiscard]] Status validate_phase(const AirlightPhase& phase, std::string_view component = "ParticipatingMedium");

}  // namespace brume::airlight

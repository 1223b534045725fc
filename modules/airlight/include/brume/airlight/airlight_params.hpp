// Parameters of the analytic airlight model (phase mode, order, table sizes) and their validation.
//
// The ECS components (ParticipatingMedium, PointLight) live in engine/scene; they call
// validate_medium_params / validate_point_light so both report the same field names and values.
#pragma once

#include <array>
#include <string_view>

#include "airlight_constants.h"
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
  int h_size_a = BRUME_AIRLIGHT_H_SIZE_A, h_size_b = BRUME_AIRLIGHT_H_SIZE_B;  // H: a = sqrt(u/(1+u)), rows h_axis_s(b)
  int j_size_a = BRUME_AIRLIGHT_J_SIZE_A, j_size_b = BRUME_AIRLIGHT_J_SIZE_B,
      j_layers = BRUME_AIRLIGHT_J_LAYERS;  // J: a = sqrt(T/T_max), b = θ/π, half-octaves in n
  bool legendre = true;                             // H_0..H_7 and J_0..J_7 (g changes per frame)
  bool exact = false;                               // HG tables for exact_g (a new g needs a rebuild)
  double exact_g = 0.0;
};

// The module's error catalogue (stable: tests assert them; airlight's row of error_ranges.hpp is 5000-5099).
#define BRUME_AIRLIGHT_ERRORS(X)                                                          \
  X(bad_extinction, 5001, "an extinction coefficient is negative or not finite")         \
  X(bad_asymmetry, 5002, "the phase asymmetry g is not inside (-1, 1)")                  \
  X(bad_albedo, 5003, "the albedo is not inside [0, 1]")                                 \
  X(bad_intensity, 5004, "a light intensity is negative or not finite")                  \
  X(bad_order, 5005, "a Legendre order lies outside the tables' orders")                 \
  X(invalid_desc, 5010, "an AirlightModuleDesc field is out of range")                   \
  X(unknown_parameter, 5011, "a parameter name the airlight module does not have")       \
  X(tool_usage, 5020, "an airlight tool's command line is malformed")                     \
  X(tool_input, 5021, "an airlight tool's input file is missing, unreadable or invalid") \
  X(gl_eval, 5022, "the GL evaluation program failed to build")
BRUME_ERROR_CATALOGUE(AirlightErrc, airlight, BRUME_AIRLIGHT_ERRORS);

// The validation codes as ints (Error::code), as the tests compare them.
inline constexpr int kErrBadExtinction = static_cast<int>(AirlightErrc::bad_extinction);
inline constexpr int kErrBadAsymmetry = static_cast<int>(AirlightErrc::bad_asymmetry);
inline constexpr int kErrBadAlbedo = static_cast<int>(AirlightErrc::bad_albedo);
inline constexpr int kErrBadIntensity = static_cast<int>(AirlightErrc::bad_intensity);
inline constexpr int kErrBadOrder = static_cast<int>(AirlightErrc::bad_order);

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

// Mathematical constants shared by the engine and modules (double; cast where float is needed).
#pragma once

namespace brume::math {

inline constexpr double kPi = 3.14159265358979323846264338327950288;
inline constexpr double kHalfPi = kPi / 2.0;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kFourPi = 4.0 * kPi;
inline constexpr double kInvFourPi = 1.0 / kFourPi;

}  // namespace brume::math

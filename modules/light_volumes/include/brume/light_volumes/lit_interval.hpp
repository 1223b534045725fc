// LitInterval: one lit stretch [a, b] of a view ray (metres from the eye), and the checks a list of them must pass.
#pragma once

#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::light_volumes {

struct LitInterval {
  double a = 0.0;                                     // entry, m from the eye, finite, >= 0
  double b = std::numeric_limits<double>::infinity();  // exit, m, >= a; +inf: lit to infinity
};

// Each interval has a finite a >= 0 and b >= a (b may be +inf, never NaN); the list is sorted and
// disjoint (b_i <= a_{i+1}: touching is allowed, overlapping would count a stretch twice). The
// message names `where` and the interval's index and values.
[[nodiscard]] Status validate_lit_intervals(std::span<const LitInterval> lit, std::string_view where);

// The intervals cut to [0, length] (length may be +inf), empty ones dropped: what a surface at
// eye distance `length` leaves of them.
[[nodiscard]] std::vector<LitInterval> clip_lit_intervals(std::span<const LitInterval> lit, double length);

// Total lit length inside [0, length] (m).
[[nodiscard]] double lit_length(std::span<const LitInterval> lit, double length);

}  // namespace brume::light_volumes

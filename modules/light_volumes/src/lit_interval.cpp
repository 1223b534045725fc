// Checks, clipping and length of lists of lit intervals.
#include "brume/light_volumes/lit_interval.hpp"

#include <algorithm>
#include <cmath>

#include "brume/light_volumes/light_volumes_error.hpp"

namespace brume::light_volumes {

Status validate_lit_intervals(std::span<const LitInterval> lit, std::string_view where) {
  for (std::size_t i = 0; i < lit.size(); ++i) {
    const LitInterval& l = lit[i];
    if (!std::isfinite(l.a) || l.a < 0.0 || std::isnan(l.b) || l.b < l.a)
      return make_error(LightVolumesErrc::bad_interval, "{}: lit[{}] = [{}, {}] must have 0 <= a <= b, a finite", where,
                        i, l.a, l.b);
    if (i > 0 && l.a < lit[i - 1].b)
      return make_error(LightVolumesErrc::overlapping_intervals,
                        "{}: lit[{}] = [{}, {}] starts before lit[{}] ends ({}): intervals must be sorted and disjoint",
                        where, i, l.a, l.b, i - 1, lit[i - 1].b);
  }
  return {};
}

std::vector<LitInterval> clip_lit_intervals(std::span<const LitInterval> lit, double length) {
  std::vector<LitInterval> out;
  for (const LitInterval& l : lit) {
    const double a = std::max(l.a, 0.0), b = std::min(l.b, length);
    if (b > a) out.push_back({a, b});
  }
  return out;
}

double lit_length(std::span<const LitInterval> lit, double length) {
  double sum = 0.0;
  for (const LitInterval& l : clip_lit_intervals(lit, length)) sum += l.b - l.a;
  return sum;
}

}  // namespace brume::light_volumes

#include "subsurface_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace brume::subsurface_cases {

BinErrors bin_errors(const std::vector<double>& value, const std::vector<double>& reference,
                     const std::vector<double>& area, const std::vector<double>& theta_deg, const std::vector<bool>& seen) {
  BinErrors e;
  const double peak = reference.empty() ? 0.0 : *std::max_element(reference.begin(), reference.end());
  double num = 0.0, den = 0.0, num_f = 0.0, den_f = 0.0, num_b = 0.0, den_b = 0.0, sum_rel = 0.0;
  for (std::size_t b = 0; b < reference.size(); ++b) {
    if (!seen[b] || !(reference[b] > 0.005 * peak) || !(reference[b] > 0.0)) continue;
    const double rel = value[b] / reference[b] - 1.0;
    sum_rel += std::fabs(rel);
    if (std::fabs(rel) > e.worst) e.worst = std::fabs(rel), e.worst_theta_deg = theta_deg[b];
    const double d = area[b] * (value[b] - reference[b]), r = area[b] * reference[b];
    num += d, den += r;
    if (theta_deg[b] < 90.0) num_f += d, den_f += r;
    else num_b += d, den_b += r;
    ++e.bins;
  }
  if (e.bins > 0) e.mean_abs_rel = sum_rel / static_cast<double>(e.bins);
  e.bias = den > 0.0 ? num / den : 0.0;
  e.bias_front = den_f > 0.0 ? num_f / den_f : 0.0;
  e.bias_back = den_b > 0.0 ? num_b / den_b : 0.0;
  return e;
}

}  // namespace brume::subsurface_cases

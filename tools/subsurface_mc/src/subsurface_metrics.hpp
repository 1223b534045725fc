// Error of a technique's readout against the Monte Carlo reference of the same case: per channel
// over the bins where the reference is not tiny (>= 0.5% of its largest bin, where
// the total's standard error is at most 6%: mc_reference.md) and a pixel saw the bin.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace brume::subsurface_cases {

struct BinErrors {
  double mean_abs_rel = 0.0;  // mean over the bins of |T / MC - 1|
  double bias = 0.0;          // sum area (T - MC) / sum area MC: the error of the exiting flux
  double bias_front = 0.0;    // ... over theta < 90 deg (the lit side)
  double bias_back = 0.0;     // ... over theta > 90 deg
  double worst = 0.0;         // the largest |T / MC - 1| ...
  double worst_theta_deg = 0.0;  // ... and its bin's centre
  std::size_t bins = 0;       // how many bins counted
};

// `value` and `reference` per bin, `area` the bins' relative areas, `theta_deg` their centres.
[[nodiscard]] BinErrors bin_errors(const std::vector<double>& value, const std::vector<double>& reference,
                                   const std::vector<double>& area, const std::vector<double>& theta_deg,
                                   const std::vector<bool>& seen);

}  // namespace brume::subsurface_cases

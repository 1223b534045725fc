// The gap between two in-scatter frames of the same view: |a - b| / max(b, 1% of b's peak), every pixel and colour channel.
#pragma once

#include <algorithm>
#include <cmath>

#include "light_volumes_frame.hpp"

namespace brume::light_volumes::test {

struct FrameGap {
  double mean = 0.0, worst = 0.0, peak = 0.0;
  int worst_x = 0, worst_y = 0;
};

inline FrameGap frame_gap(const FrameResult& a, const FrameResult& b, int width) {
  FrameGap g;
  for (const float v : b.inscatter) g.peak = std::max(g.peak, static_cast<double>(v));
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < b.inscatter.size(); ++i) {
    if (i % 4 == 3) continue;
    const double ref = b.inscatter[i];
    const double e = std::abs(static_cast<double>(a.inscatter[i]) - ref) / std::max(ref, 0.01 * g.peak);
    sum += e;
    ++n;
    if (e > g.worst) {
      g.worst = e;
      g.worst_x = static_cast<int>(i / 4) % width;
      g.worst_y = static_cast<int>(i / 4) / width;
    }
  }
  g.mean = sum / std::max(n, 1);
  return g;
}

}  // namespace brume::light_volumes::test

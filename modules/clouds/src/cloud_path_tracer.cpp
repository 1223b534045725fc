// The Monte Carlo ground truth: delta tracking, sun next-event estimation, HG sampling, sky on escape.
#include "brume/clouds/cloud_path_tracer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"
#include "brume/clouds/henyey_greenstein.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::clouds {

namespace {

constexpr double kRouletteWeight = 0.25;

// kappa of the voxel containing p (p inside the box).
double extinction_at(const CloudMedium& m, const glm::dvec3& p) {
  std::uint32_t c[3];
  for (int a = 0; a < 3; ++a) {
    const auto n = static_cast<std::int64_t>(m.size[static_cast<std::size_t>(a)]);
    const auto i = static_cast<std::int64_t>(std::floor((p[a] - m.origin_m[a]) / m.spacing_m[a]));
    c[a] = static_cast<std::uint32_t>(std::clamp<std::int64_t>(i, 0, n - 1));
  }
  return m.extinction[m.index(c[0], c[1], c[2])];
}

// A unit vector at cosine `mu` from d, at azimuth 2 pi u.
glm::dvec3 rotate_about(const glm::dvec3& d, double mu, double u) {
  const glm::dvec3 a = std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 e1 = glm::normalize(glm::cross(d, a));
  const glm::dvec3 e2 = glm::cross(d, e1);
  const double phi = 2.0 * std::numbers::pi * u;
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  return glm::normalize(mu * d + s * (std::cos(phi) * e1 + std::sin(phi) * e2));
}

struct Sample {
  double background = 0.0, single = 0.0, multiple = 0.0;
};

Sample trace(const CloudMedium& m, const CloudLighting& l, double kappa_max, glm::dvec3 p, glm::dvec3 d,
             math::SplitMix64& rng) {
  Sample out;
  double w = 1.0;
  std::uint32_t collisions = 0;
  for (;;) {
    double t0 = 0.0, t1 = 0.0;
    const bool hits = kappa_max > 0.0 && clip_to_box(m, p, d, 1e12, t0, t1);
    bool collided = false;
    if (hits) {
      double t = t0;
      for (;;) {
        t -= std::log(1.0 - rng.uniform_double()) / kappa_max;
        if (t >= t1) break;
        if (rng.uniform_double() * kappa_max < extinction_at(m, p + d * t)) {
          collided = true;
          break;
        }
      }
      if (collided) p += d * t;
    }
    if (!collided) {
      const double sky = w * sky_radiance(l, d);
      (collisions == 0 ? out.background : (collisions == 1 ? out.single : out.multiple)) += sky;
      return out;
    }
    ++collisions;
    w *= m.albedo;
    if (w == 0.0) return out;
    if (l.sun_irradiance > 0.0) {
      const double Ts = std::exp(-optical_depth(m, p, -l.sun_travel, 1e12));
      const double sun = w * hg_phase(m.g, glm::dot(l.sun_travel, -d)) * l.sun_irradiance * Ts;
      (collisions == 1 ? out.single : out.multiple) += sun;
    }
    if (w < kRouletteWeight) {
      if (rng.uniform_double() * kRouletteWeight >= w) return out;
      w = kRouletteWeight;
    }
    const double mu = hg_sample_cos(m.g, rng.uniform_double());
    d = rotate_about(d, mu, rng.uniform_double());
  }
}

}  // namespace

std::vector<float> PathTracedImage::total() const {
  std::vector<float> t(background.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = background[i] + single[i] + multiple[i];
  return t;
}

Status validate(const PathTracerSettings& s) {
  if (s.samples_per_pixel < 1 || s.samples_per_pixel > (1u << 20))
    return make_error(code(CloudsErrc::invalid_settings), "cloud path tracer: samples_per_pixel: {} (must be in [1, 1048576])",
                      s.samples_per_pixel);
  return {};
}

Result<PathTracedImage> path_trace_cloud(const CloudMedium& m, const CloudLighting& l, const CloudCamera& camera,
                                         const PathTracerSettings& s, const jobs::ParallelFor& parallel) {
  BRUME_TRY(validate(m));
  BRUME_TRY(validate(l));
  BRUME_TRY(validate(camera));
  BRUME_TRY(validate(s));
  const double kappa_max = static_cast<double>(*std::max_element(m.extinction.begin(), m.extinction.end()));
  PathTracedImage img;
  img.width = camera.width;
  img.height = camera.height;
  img.samples_per_pixel = s.samples_per_pixel;
  const std::size_t np = static_cast<std::size_t>(camera.width) * camera.height;
  img.background.assign(np, 0.0f);
  img.single.assign(np, 0.0f);
  img.multiple.assign(np, 0.0f);
  img.variance.assign(np, 0.0f);
  parallel(camera.height, 1, [&](std::uint32_t y0, std::uint32_t y1) {
    for (std::uint32_t y = y0; y < y1; ++y) {
      for (std::uint32_t x = 0; x < camera.width; ++x) {
        const std::size_t px = static_cast<std::size_t>(y) * camera.width + x;
        math::SplitMix64 rng(math::SplitMix64::mix(s.seed ^ math::SplitMix64::mix(px + 1)));
        double b = 0.0, ss = 0.0, ms = 0.0, sq = 0.0;
        for (std::uint32_t k = 0; k < s.samples_per_pixel; ++k) {
          // Jittered within the pixel: the pixel's mean, like the gather's centre ray for smooth images.
          const glm::dvec3 d = pixel_direction(camera, x + rng.uniform_double() - 0.5, y + rng.uniform_double() - 0.5);
          const Sample smp = trace(m, l, kappa_max, camera.position_m, d, rng);
          b += smp.background;
          ss += smp.single;
          ms += smp.multiple;
          const double tot = smp.background + smp.single + smp.multiple;
          sq += tot * tot;
        }
        const double n = s.samples_per_pixel;
        img.background[px] = static_cast<float>(b / n);
        img.single[px] = static_cast<float>(ss / n);
        img.multiple[px] = static_cast<float>(ms / n);
        const double mean = (b + ss + ms) / n;
        img.variance[px] = static_cast<float>(std::max(0.0, sq / n - mean * mean) * n / std::max(1.0, n - 1.0));
      }
    }
  });
  return img;
}

}  // namespace brume::clouds

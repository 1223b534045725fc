// Analogue Monte Carlo: exponential free paths, absorption with probability sigma_a / sigma_t at
// each interaction, HG scattering, Fresnel at every boundary hit (reflected with probability R).
#include "brume/subsurface_mc/random_walk.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

namespace brume::subsurface_mc {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vec {
  double x, y, z;
};
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// splitmix64 as a stream per photon: its state starts from (seed, photon) mixed, so photon i's
// numbers do not depend on how many numbers the photons before it used.
class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t photon) : s_(mix(seed * 0x9E3779B97F4A7C15ull ^ mix(photon + 0x632BE59BD9B4E019ull))) {}
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t next() { return mix(s_ += 0x9E3779B97F4A7C15ull); }
  std::uint64_t s_;
};

// Unpolarised Fresnel reflectance from index n1 into n2 at cos(incidence) cos_i in [0, 1].
double fresnel(double cos_i, double n1, double n2) {
  const double sin_t2 = (n1 / n2) * (n1 / n2) * (1.0 - cos_i * cos_i);
  if (sin_t2 >= 1.0) return 1.0;
  const double cos_t = std::sqrt(1.0 - sin_t2);
  const double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
  const double rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

// A direction at angle acos(mu) from d, azimuth phi (any frame about d).
Vec turn(Vec d, double mu, double phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  const Vec a = std::fabs(d.z) < 0.9 ? Vec{0, 0, 1} : Vec{1, 0, 0};
  Vec t1{a.y * d.z - a.z * d.y, a.z * d.x - a.x * d.z, a.x * d.y - a.y * d.x};
  const double l = std::sqrt(dot(t1, t1));
  t1 = (1.0 / l) * t1;
  const Vec t2{d.y * t1.z - d.z * t1.y, d.z * t1.x - d.x * t1.z, d.x * t1.y - d.y * t1.x};
  return (mu * d) + (s * std::cos(phi)) * t1 + (s * std::sin(phi)) * t2;
}

// Henyey-Greenstein cosine by inversion of its CDF.
double sample_hg(double g, double u) {
  if (std::fabs(g) < 1e-6) return 1.0 - 2.0 * u;
  const double q = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
  return std::clamp((1.0 + g * g - q * q) / (2.0 * g), -1.0, 1.0);
}

Status check_photons(std::uint64_t photons, std::uint32_t max_events, const char* where) {
  if (photons == 0) return make_error(SubsurfaceMcErrc::bad_walk, "{}: photons = 0", where);
  if (max_events == 0) return make_error(SubsurfaceMcErrc::bad_walk, "{}: max_events = 0", where);
  return {};
}

Status check_tally(std::uint32_t threads, double exit_cone_cos, const char* where) {
  if (threads == 0 || threads > 256)
    return make_error(SubsurfaceMcErrc::bad_walk, "{}: threads = {} is not in [1, 256]", where, threads);
  if (!(exit_cone_cos > 0.0 && exit_cone_cos < 1.0))
    return make_error(SubsurfaceMcErrc::bad_walk, "{}: exit_cone_cos = {} is not in (0, 1)", where, exit_cone_cos);
  return {};
}

// Walks photons [0, photons) on `threads` threads, each a contiguous range into its own Tally,
// then sums the tallies (integer counts: the sum does not depend on the split).
template <class Tally, class PerPhoton>
Tally run_photons(std::uint64_t photons, std::uint32_t threads, const Tally& zero, PerPhoton per_photon) {
  std::vector<Tally> parts(threads, zero);
  auto range = [&](std::uint32_t t) {
    const std::uint64_t lo = photons * t / threads, hi = photons * (t + 1) / threads;
    for (std::uint64_t i = lo; i < hi; ++i) per_photon(i, parts[t]);
  };
  std::vector<std::thread> pool;
  for (std::uint32_t t = 1; t < threads; ++t) pool.emplace_back(range, t);
  range(0);
  for (std::thread& th : pool) th.join();
  Tally sum = zero;
  for (const Tally& p : parts) sum += p;
  return sum;
}

// cos of the outside exit angle of a photon leaving along d through a wall of outward normal n.
double exit_cos(double cos_inside, double eta) {
  return std::sqrt(std::max(0.0, 1.0 - eta * eta * (1.0 - cos_inside * cos_inside)));
}

struct Counts {
  std::uint64_t reflected = 0, single = 0, absorbed = 0, lost = 0, specular = 0, cone = 0, cone_single = 0;
  std::vector<std::uint64_t> bins, bins_single, bins_cone, bins_cone_single;
  Counts& operator+=(const Counts& o) {
    reflected += o.reflected, single += o.single, absorbed += o.absorbed, lost += o.lost, specular += o.specular;
    cone += o.cone, cone_single += o.cone_single;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      bins[b] += o.bins[b], bins_single[b] += o.bins_single[b];
      bins_cone[b] += o.bins_cone[b], bins_cone_single[b] += o.bins_cone_single[b];
    }
    return *this;
  }
};
Counts zero_counts(std::uint32_t bins) {
  Counts c;
  c.bins.assign(bins, 0), c.bins_single.assign(bins, 0), c.bins_cone.assign(bins, 0), c.bins_cone_single.assign(bins, 0);
  return c;
}

enum class Fate { reflected, absorbed, lost };

// One photon inside the medium from `p` along `d` until it leaves through the boundary, is
// absorbed or runs out of events. `boundary(p, d)` gives the distance to the boundary along d;
// `normal(p)` the outward normal there.
template <class Boundary, class Normal>
Fate walk(const Medium& m, std::uint32_t max_events, Rng& rng, Vec& p, Vec& d, std::uint32_t& scatterings,
          Boundary boundary, Normal normal) {
  const double sigma_t = m.sigma_s + m.sigma_a;
  const double absorb = m.sigma_a / sigma_t;
  scatterings = 0;
  for (std::uint32_t events = 0; events < max_events; ++events) {
    const double t = -std::log1p(-rng.uniform()) / sigma_t;
    const double to_wall = boundary(p, d);
    if (t >= to_wall) {
      p = p + to_wall * d;
      const Vec n = normal(p);
      const double cos_i = dot(d, n);
      if (rng.uniform() < fresnel(cos_i, m.eta, 1.0)) {
        d = d + (-2.0 * cos_i) * n;  // internal reflection; the next free path starts afresh
        continue;
      }
      return Fate::reflected;
    }
    p = p + t * d;
    if (rng.uniform() < absorb) return Fate::absorbed;
    d = turn(d, sample_hg(m.g, rng.uniform()), 2.0 * kPi * rng.uniform());
    ++scatterings;
  }
  return Fate::lost;
}

}  // namespace

Status validate(const Medium& m) {
  if (!std::isfinite(m.sigma_s) || m.sigma_s < 0.0)
    return make_error(SubsurfaceMcErrc::bad_walk, "Medium: sigma_s = {} is not finite and >= 0", m.sigma_s);
  if (!std::isfinite(m.sigma_a) || m.sigma_a < 0.0)
    return make_error(SubsurfaceMcErrc::bad_walk, "Medium: sigma_a = {} is not finite and >= 0", m.sigma_a);
  if (!(m.sigma_s + m.sigma_a > 0.0))
    return make_error(SubsurfaceMcErrc::bad_walk, "Medium: sigma_s + sigma_a = 0 (no medium)");
  if (!(m.g > -1.0 && m.g < 1.0)) return make_error(SubsurfaceMcErrc::bad_walk, "Medium: g = {} is not in (-1, 1)", m.g);
  if (!(m.eta >= 1.0 && m.eta <= 3.0)) return make_error(SubsurfaceMcErrc::bad_walk, "Medium: eta = {} is not in [1, 3]", m.eta);
  return {};
}

Result<SlabResult> walk_slab(const Medium& m, const SlabSettings& s) {
  BRUME_TRY(validate(m));
  BRUME_TRY(check_photons(s.photons, s.max_events, "walk_slab"));
  if (!(std::isfinite(s.r_max) && s.r_max > 0.0) || s.r_bins == 0)
    return make_error(SubsurfaceMcErrc::bad_walk, "walk_slab: r_max = {} and r_bins = {} must be finite, > 0", s.r_max,
                      s.r_bins);
  BRUME_TRY(check_tally(s.threads, s.exit_cone_cos, "walk_slab"));
  const double bin_w = s.r_max / s.r_bins;
  auto boundary = [](Vec p, Vec d) { return d.z > 0.0 ? -p.z / d.z : INFINITY; };
  auto normal = [](Vec) { return Vec{0, 0, 1}; };
  const Counts c = run_photons(s.photons, s.threads, zero_counts(s.r_bins), [&](std::uint64_t i, Counts& t) {
    Rng rng(s.seed, i);
    Vec p{0, 0, 0}, d{0, 0, -1};
    std::uint32_t k = 0;
    switch (walk(m, s.max_events, rng, p, d, k, boundary, normal)) {
      case Fate::reflected: {
        ++t.reflected;
        if (k == 1) ++t.single;
        if (exit_cos(d.z, m.eta) >= s.exit_cone_cos) {
          ++t.cone;
          if (k == 1) ++t.cone_single;
        }
        const double r = std::hypot(p.x, p.y);
        const auto b = static_cast<std::size_t>(r / bin_w);
        if (b < t.bins.size()) ++t.bins[b];
        break;
      }
      case Fate::absorbed: ++t.absorbed; break;
      case Fate::lost: ++t.lost; break;
    }
  });
  const auto n = static_cast<double>(s.photons);
  SlabResult out;
  out.reflectance = static_cast<double>(c.reflected) / n;
  out.reflectance_single = static_cast<double>(c.single) / n;
  out.absorbed = static_cast<double>(c.absorbed) / n;
  out.lost = static_cast<double>(c.lost) / n;
  out.reflectance_std_error = std::sqrt(out.reflectance * (1.0 - out.reflectance) / n);
  const double cone_share = 1.0 - s.exit_cone_cos * s.exit_cone_cos;
  const double pc = static_cast<double>(c.cone) / n;
  out.reflectance_cone = pc / cone_share;
  out.reflectance_cone_single = static_cast<double>(c.cone_single) / n / cone_share;
  out.reflectance_cone_std_error = std::sqrt(pc * (1.0 - pc) / n) / cone_share;
  for (std::uint32_t b = 0; b < s.r_bins; ++b) {
    const double r0 = b * bin_w, r1 = (b + 1) * bin_w;
    out.r_mid.push_back(0.5 * (r0 + r1));
    out.rd_r.push_back(static_cast<double>(c.bins[b]) / n / (kPi * (r1 * r1 - r0 * r0)));
  }
  return out;
}

Result<SphereResult> walk_sphere(const Medium& m, const SphereSettings& s) {
  BRUME_TRY(validate(m));
  BRUME_TRY(check_photons(s.photons, s.max_events, "walk_sphere"));
  if (!(std::isfinite(s.radius) && s.radius > 0.0) || s.theta_bins == 0)
    return make_error(SubsurfaceMcErrc::bad_walk, "walk_sphere: radius = {} and theta_bins = {} must be finite, > 0",
                      s.radius, s.theta_bins);
  BRUME_TRY(check_tally(s.threads, s.exit_cone_cos, "walk_sphere"));
  const double big_r = s.radius;
  auto boundary = [big_r](Vec p, Vec d) {
    const double b = dot(p, d), c = dot(p, p) - big_r * big_r;
    return -b + std::sqrt(std::max(0.0, b * b - c));
  };
  auto normal = [big_r](Vec p) { return (1.0 / big_r) * p; };
  const Counts c = run_photons(s.photons, s.threads, zero_counts(s.theta_bins), [&](std::uint64_t i, Counts& t) {
    Rng rng(s.seed, i);
    const double rr = big_r * std::sqrt(rng.uniform()), phi = 2.0 * kPi * rng.uniform();
    Vec p{rr * std::cos(phi), rr * std::sin(phi), 0.0};
    p.z = std::sqrt(std::max(0.0, big_r * big_r - p.x * p.x - p.y * p.y));
    const Vec n = normal(p);
    const double cos_i = n.z;  // the light travels along -z
    if (rng.uniform() < fresnel(cos_i, 1.0, m.eta)) {
      ++t.specular;
      return;
    }
    const double cos_t = std::sqrt(std::max(0.0, 1.0 - (1.0 - cos_i * cos_i) / (m.eta * m.eta)));
    Vec d = (1.0 / m.eta) * Vec{0, 0, -1} + (cos_i / m.eta - cos_t) * n;
    std::uint32_t k = 0;
    switch (walk(m, s.max_events, rng, p, d, k, boundary, normal)) {
      case Fate::reflected: {
        ++t.reflected;
        const double theta = std::acos(std::clamp(p.z / std::sqrt(dot(p, p)), -1.0, 1.0));
        const auto b = std::min<std::size_t>(t.bins.size() - 1, static_cast<std::size_t>(theta / kPi * s.theta_bins));
        ++t.bins[b];
        if (k == 1) ++t.bins_single[b];
        if (exit_cos(dot(d, normal(p)), m.eta) >= s.exit_cone_cos) {
          ++t.bins_cone[b];
          if (k == 1) ++t.bins_cone_single[b];
        }
        break;
      }
      case Fate::absorbed: ++t.absorbed; break;
      case Fate::lost: ++t.lost; break;
    }
  });
  const auto n = static_cast<double>(s.photons);
  SphereResult out;
  out.specular = static_cast<double>(c.specular) / n;
  out.transmitted_out = static_cast<double>(c.reflected) / n;
  out.absorbed = static_cast<double>(c.absorbed) / n;
  out.lost = static_cast<double>(c.lost) / n;
  // Incident flux through the projected disc: pi R^2 per unit irradiance.
  const double incident = kPi * big_r * big_r;
  const double cone_share = 1.0 - s.exit_cone_cos * s.exit_cone_cos;
  for (std::uint32_t b = 0; b < s.theta_bins; ++b) {
    const double t0 = kPi * b / s.theta_bins, t1 = kPi * (b + 1) / s.theta_bins;
    out.theta_mid.push_back(0.5 * (t0 + t1));
    const double scale = incident / (2.0 * kPi * big_r * big_r * (std::cos(t0) - std::cos(t1)));
    const double p = static_cast<double>(c.bins[b]) / n, pc = static_cast<double>(c.bins_cone[b]) / n;
    out.exitance.push_back(p * scale);
    out.exitance_single.push_back(static_cast<double>(c.bins_single[b]) / n * scale);
    out.exitance_std_error.push_back(std::sqrt(p * (1.0 - p) / n) * scale);
    out.exitance_cone.push_back(pc * scale / cone_share);
    out.exitance_cone_single.push_back(static_cast<double>(c.bins_cone_single[b]) / n * scale / cone_share);
    out.exitance_cone_std_error.push_back(std::sqrt(pc * (1.0 - pc) / n) * scale / cone_share);
  }
  return out;
}

}  // namespace brume::subsurface_mc

// Reduced incident radiance: parallel-ray Beer's-law walks per direction, Q0 / Q1 / sun per voxel.
#include "brume/clouds/incident_radiance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"

namespace brume::clouds {

namespace {

// Rays of one direction go to kRowGroups accumulators by bands of kTile lattice rows (band b to
// group b mod kRowGroups), walked in parallel and summed per voxel in group order: the result
// depends on these constants, never on the thread count. Interleaved bands keep the groups'
// work equal.
constexpr std::size_t kRowGroups = 4;
constexpr std::size_t kTile = 4;
// Voxels per chunk when the groups are folded into the per-voxel sums.
constexpr std::uint32_t kVoxelGrain = 16384;

// Below this optical depth a segment's mean decay comes from its series (exact to rounding to
// tau^9 / 10!), and its decay e^{-tau} = 1 - tau * mean from the same numbers: one exp per
// thick segment, none per thin or empty one.
constexpr double kSeriesDepth = 1.0 / 32.0;

// Mean of e^{-x} over [0, tau] relative to its start, (1 - e^{-tau}) / tau, and e^{-tau}.
struct Decay {
  double mean;
  double end;
};

Decay segment_decay(double tau) {
  if (tau > kSeriesDepth) {
    const double e = std::exp(-tau);
    return {(1.0 - e) / tau, e};
  }
  // sum_k (-tau)^k / (k + 1)!, k = 0..8, Horner.
  double mean = 1.0 / 362880.0;
  for (const double f : {40320.0, 5040.0, 720.0, 120.0, 24.0, 6.0, 2.0, 1.0}) mean = 1.0 / f - tau * mean;
  return {mean, 1.0 - tau * mean};
}

// One direction's parallel rays: a square lattice on the plane normal to `travel`, covering the
// box's shadow on it, starting on a plane in front of the whole box.
struct RayLattice {
  glm::dvec3 travel, u, v;
  double u0 = 0.0, v0 = 0.0, spacing = 0.0, start = 0.0, far = 0.0;
  std::size_t nu = 0, nv = 0;
};

RayLattice ray_lattice(const CloudMedium& m, const glm::dvec3& travel, double rays_per_voxel) {
  RayLattice L;
  L.travel = travel;
  // The ray plane's axes: u normal to travel and to the box axis least aligned with it.
  const glm::dvec3 a = glm::abs(travel);
  const glm::dvec3 axis = (a.x <= a.y && a.x <= a.z) ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  L.u = glm::normalize(glm::cross(travel, axis));
  L.v = glm::cross(travel, L.u);
  double u1 = -std::numeric_limits<double>::infinity(), v1 = u1, w0 = -u1;
  L.u0 = L.v0 = w0;
  const glm::dvec3 ext = m.extent_m();
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p = m.origin_m + ext * glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    L.u0 = std::min(L.u0, glm::dot(p, L.u));
    u1 = std::max(u1, glm::dot(p, L.u));
    L.v0 = std::min(L.v0, glm::dot(p, L.v));
    v1 = std::max(v1, glm::dot(p, L.v));
    w0 = std::min(w0, glm::dot(p, travel));
  }
  const double h = std::min({m.spacing_m.x, m.spacing_m.y, m.spacing_m.z});
  L.spacing = h / rays_per_voxel;
  L.nu = static_cast<std::size_t>(std::ceil((u1 - L.u0) / L.spacing));
  L.nv = static_cast<std::size_t>(std::ceil((v1 - L.v0) / L.spacing));
  L.start = w0 - h;
  L.far = glm::length(ext) + 2.0 * h;
  return L;
}

// Per voxel, the rays' summed segment lengths and length-weighted mean transmittances.
struct SegmentSums {
  double length = 0.0;
  double weighted = 0.0;
};

// A ray's voxels and the lengths it travels in them, in order.
struct RaySegments {
  std::vector<std::int64_t> voxel;
  std::vector<double> length;
  std::size_t count = 0;
  explicit RaySegments(const CloudMedium& m) {
    const std::size_t most = std::size_t{m.size[0]} + m.size[1] + m.size[2];
    voxel.resize(most);
    length.resize(most);
  }
};

// One ray's exact voxel walk (grid_traversal.hpp's, with the next crossings advanced by their
// constant spacing along the ray instead of recomputed by a division, which sat on the walk's
// loop-carried chain). Only the geometry: the transmittance runs over the list afterwards, so
// the two dependency chains do not wait on each other.
void trace_ray(const CloudMedium& m, const glm::dvec3& origin, const glm::dvec3& dir, double t_max, RaySegments& out) {
  out.count = 0;
  double t = 0.0, t_end = 0.0;
  if (!clip_to_box(m, origin, dir, t_max, t, t_end)) return;
  const glm::dvec3 entry = origin + dir * (t + 1e-7 * (t_end - t));
  std::int64_t step_index[3];
  std::int64_t left[3];  // crossings left along each axis before the ray leaves the box
  double t_plane[3], t_delta[3];
  std::int64_t index = 0;
  std::int64_t stride = 1;
  for (int a = 0; a < 3; ++a) {
    const auto n = static_cast<std::int64_t>(m.size[static_cast<std::size_t>(a)]);
    const auto c = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((entry[a] - m.origin_m[a]) / m.spacing_m[a])), 0, n - 1);
    index += c * stride;
    if (dir[a] == 0.0) {
      step_index[a] = 0;
      left[a] = 0;
      t_plane[a] = t_delta[a] = std::numeric_limits<double>::infinity();
    } else {
      const bool up = dir[a] > 0.0;
      step_index[a] = up ? stride : -stride;
      left[a] = up ? n - 1 - c : c;
      const double plane = m.origin_m[a] + static_cast<double>(c + (up ? 1 : 0)) * m.spacing_m[a];
      t_plane[a] = (plane - origin[a]) / dir[a];
      t_delta[a] = m.spacing_m[a] / std::abs(dir[a]);
    }
    stride *= n;
  }
  std::int64_t* voxel = out.voxel.data();
  double* length = out.length.data();
  std::size_t k = 0;
  // The three axes in scalars with selects rather than arrays indexed by the chosen axis: the
  // store-and-reload of an indexed array lengthened the loop-carried chain.
  double tx = t_plane[0], ty = t_plane[1], tz = t_plane[2];
  std::int64_t lx = left[0], ly = left[1], lz = left[2];
  for (;;) {
    // The first axis with the smallest crossing (ties: the lowest axis).
    const bool x_first = tx <= ty && tx <= tz;
    const bool y_first = !x_first && ty <= tz;
    const double t_next = x_first ? tx : (y_first ? ty : tz);
    const double t_exit = std::min(std::max(t_next, t), t_end);
    voxel[k] = index;
    length[k] = t_exit - t;
    ++k;
    const std::int64_t left_here = x_first ? lx : (y_first ? ly : lz);
    if (t_exit >= t_end || left_here == 0) break;
    t = t_exit;
    if (x_first) {
      --lx;
      index += step_index[0];
      tx += t_delta[0];
    } else if (y_first) {
      --ly;
      index += step_index[1];
      ty += t_delta[1];
    } else {
      --lz;
      index += step_index[2];
      tz += t_delta[2];
    }
  }
  out.count = k;
}

// Beer's law along one traced ray: each segment's length and length-weighted mean transmittance
// into its voxel's sums.
void add_ray(const CloudMedium& m, const RaySegments& r, SegmentSums* sums) {
  const float* kappa = m.extinction.data();
  double T = 1.0;
  for (std::size_t k = 0; k < r.count; ++k) {
    const double l = r.length[k];
    SegmentSums& s = sums[r.voxel[k]];
    s.length += l;
    const float kv = kappa[r.voxel[k]];
    if (kv == 0.0f) {
      s.weighted += l * T;
    } else {
      const Decay d = segment_decay(static_cast<double>(kv) * l);
      s.weighted += l * T * d.mean;
      T *= d.end;
    }
  }
}

// Walks the lattice rows of one group into sums (one entry per voxel), in tiles of kTile x kTile
// neighbouring rays: they cross nearly the same voxels, so the tile's rays after its first find
// their voxels' sums in cache (a whole row of rays touches megabytes; a tile, kilobytes).
void walk_row_group(const CloudMedium& m, const RayLattice& L, std::size_t group, SegmentSums* sums) {
  RaySegments ray(m);
  for (std::size_t j0 = group * kTile; j0 < L.nv; j0 += kRowGroups * kTile) {
    const std::size_t j1 = std::min(j0 + kTile, L.nv);
    for (std::size_t i0 = 0; i0 < L.nu; i0 += kTile) {
      const std::size_t i1 = std::min(i0 + kTile, L.nu);
      for (std::size_t j = j0; j < j1; ++j) {
        const glm::dvec3 row = L.v * (L.v0 + (static_cast<double>(j) + 0.5) * L.spacing) + L.travel * L.start;
        for (std::size_t i = i0; i < i1; ++i) {
          const glm::dvec3 origin = L.u * (L.u0 + (static_cast<double>(i) + 0.5) * L.spacing) + row;
          trace_ray(m, origin, L.travel, L.far, ray);
          add_ray(m, ray, sums);
        }
      }
    }
  }
}

// One direction's walk: the row groups' sums, folded per voxel into the transmittance.
class DirectionWalk {
 public:
  explicit DirectionWalk(const CloudMedium& m) : m_(m), n_(m.voxel_count()), sums_(kRowGroups * n_) {}

  void walk(const glm::dvec3& travel, double rays_per_voxel, const jobs::ParallelFor& parallel) {
    lattice_ = ray_lattice(m_, travel, rays_per_voxel);
    parallel(static_cast<std::uint32_t>(kRowGroups), 1, [&](std::uint32_t g0, std::uint32_t g1) {
      for (std::uint32_t g = g0; g < g1; ++g) walk_row_group(m_, lattice_, g, sums_.data() + g * n_);
    });
  }

  // Voxel i's transmittance; clears its sums for the next walk.
  double take(std::size_t i) {
    double length = 0.0, weighted = 0.0;
    for (std::size_t g = 0; g < kRowGroups; ++g) {
      SegmentSums& s = sums_[g * n_ + i];
      length += s.length;
      weighted += s.weighted;
      s = {};
    }
    if (length > 0.0) return weighted / length;
    // No ray crossed this voxel (only possible through rounding at a grazing edge): its centre's
    // point value, by a walk back towards the light.
    const auto x = static_cast<std::uint32_t>(i % m_.size[0]);
    const auto y = static_cast<std::uint32_t>((i / m_.size[0]) % m_.size[1]);
    const auto z = static_cast<std::uint32_t>(i / (static_cast<std::size_t>(m_.size[0]) * m_.size[1]));
    return std::exp(-optical_depth(m_, m_.voxel_centre_m(x, y, z), -lattice_.travel, lattice_.far));
  }

 private:
  const CloudMedium& m_;
  std::size_t n_;
  std::vector<SegmentSums> sums_;
  RayLattice lattice_;
};

// Per voxel and channel, the reduced sky's sums sum_j L_j W_j T_j and sum_j L_j m_j T_j.
struct SkySums {
  double mean = 0.0;
  glm::dvec3 flux{0.0};
};

}  // namespace

Status validate(const IncidentRadianceSettings& s) {
  if (!std::isfinite(s.rays_per_voxel) || s.rays_per_voxel < 1.5)
    return make_error(code(CloudsErrc::invalid_settings), "incident radiance: rays_per_voxel: {} (must be finite and >= 1.5)",
                      s.rays_per_voxel);
  if (!std::isfinite(s.sky_rays_per_voxel) || s.sky_rays_per_voxel < 1.5)
    return make_error(code(CloudsErrc::invalid_settings),
                      "incident radiance: sky_rays_per_voxel: {} (must be finite and >= 1.5)", s.sky_rays_per_voxel);
  return {};
}

std::vector<double> voxel_transmittance(const CloudMedium& m, const glm::dvec3& travel, const IncidentRadianceSettings& s) {
  DirectionWalk walk(m);
  walk.walk(travel, s.rays_per_voxel, {});
  std::vector<double> out(m.voxel_count());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = walk.take(i);
  return out;
}

Result<std::vector<IncidentRadiance>> compute_incident_radiance_channels(const CloudMedium& m,
                                                                         std::span<const CloudLighting> channels,
                                                                         const IncidentRadianceSettings& s,
                                                                         const jobs::ParallelFor& parallel) {
  BRUME_TRY(validate(m));
  BRUME_TRY(validate(s));
  if (channels.empty())
    return make_error(code(CloudsErrc::invalid_lighting), "incident radiance: no lighting channel given");
  for (std::size_t c = 0; c < channels.size(); ++c) {
    BRUME_TRY(validate(channels[c]));
    if (channels[c].sun_travel != channels[0].sun_travel || channels[c].up != channels[0].up)
      return make_error(code(CloudsErrc::invalid_lighting),
                        "incident radiance: channel {}: sun_travel and up must equal channel 0's (one geometry)", c);
  }
  const std::size_t nc = channels.size();
  const auto& bins = direction_bins();
  std::vector<std::array<double, kDirectionBins>> sky(nc);
  for (std::size_t c = 0; c < nc; ++c) sky[c] = binned_sky(channels[c]);
  const glm::dvec3 sun_travel = channels[0].sun_travel;
  const bool sunlit =
      std::any_of(channels.begin(), channels.end(), [](const CloudLighting& l) { return l.sun_irradiance > 0.0; });
  // The sky bins that carry light in some channel.
  std::vector<std::size_t> lit_bins;
  for (std::size_t j = 0; j < kDirectionBins; ++j)
    if (std::any_of(sky.begin(), sky.end(), [&](const auto& k) { return k[j] > 0.0; })) lit_bins.push_back(j);
  const std::size_t directions = lit_bins.size() + (sunlit ? 1 : 0);

  const std::size_t n = m.voxel_count();
  const auto voxels = static_cast<std::uint32_t>(n);
  std::vector<std::vector<SkySums>> sums(nc, std::vector<SkySums>(n));
  std::vector<double> sun_T(n, 0.0);
  DirectionWalk walk(m);
  std::size_t walked = 0;
  auto report = [&] {
    ++walked;
    if (s.progress) s.progress(static_cast<double>(walked) / static_cast<double>(directions));
  };
  if (sunlit) {
    walk.walk(sun_travel, s.rays_per_voxel, parallel);
    parallel(voxels, kVoxelGrain, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t i = b; i < e; ++i) sun_T[i] = walk.take(i);
    });
    report();
  }
  for (const std::size_t j : lit_bins) {
    walk.walk(bins[j].direction, s.sky_rays_per_voxel, parallel);
    // Every voxel adds its bins in bin order whichever thread folds it.
    parallel(voxels, kVoxelGrain, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t i = b; i < e; ++i) {
        const double T = walk.take(i);
        for (std::size_t c = 0; c < nc; ++c) {
          sums[c][i].mean += sky[c][j] * bins[j].solid_angle * T;
          sums[c][i].flux += sky[c][j] * bins[j].moment * T;
        }
      }
    });
    report();
  }
  const double scale = m.albedo / (4.0 * std::numbers::pi);
  std::vector<IncidentRadiance> out(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const double E = channels[c].sun_irradiance;
    IncidentRadiance& o = out[c];
    o.sun_transmittance.resize(n);
    o.q0.resize(n);
    o.q1.resize(n);
    o.sky_mean.resize(n);
    o.sky_flux.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double k = scale * static_cast<double>(m.extinction[i]);
      const SkySums& q = sums[c][i];
      o.sun_transmittance[i] = static_cast<float>(sun_T[i]);
      o.q0[i] = static_cast<float>(k * (q.mean + E * sun_T[i]));
      o.q1[i] = glm::vec3(k * m.g * (q.flux + E * sun_T[i] * sun_travel));
      o.sky_mean[i] = static_cast<float>(q.mean / (4.0 * std::numbers::pi));
      o.sky_flux[i] = glm::vec3(q.flux / (4.0 * std::numbers::pi));
    }
  }
  return out;
}

Result<IncidentRadiance> compute_incident_radiance(const CloudMedium& m, const CloudLighting& l,
                                                   const IncidentRadianceSettings& s, const jobs::ParallelFor& parallel) {
  auto r = compute_incident_radiance_channels(m, std::span<const CloudLighting>(&l, 1), s, parallel);
  if (!r.ok()) return r.error();
  return std::move(r.value()[0]);
}

}  // namespace brume::clouds

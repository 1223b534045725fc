// The CPU final gather: exact voxel walks, single scattering of the sun, the diffusion's in-scattering.
#include "brume/clouds/cloud_gather.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_low_density.hpp"
#include "brume/clouds/cloud_viewing_cube.hpp"
#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"
#include "brume/clouds/henyey_greenstein.hpp"

namespace brume::clouds {

namespace {

// The trilinear stencil between voxel centres at a point: the corners inside the grid with a
// non-zero weight, in corner order (x fastest). Fields are averaged over the corners a predicate
// keeps, the weights renormalised over them.
struct Stencil {
  std::array<std::size_t, 8> index{};
  std::array<double, 8> weight{};
  int count = 0;
};

Stencil stencil_at(const CloudMedium& m, const glm::dvec3& p) {
  const glm::dvec3 c = (p - m.origin_m) / m.spacing_m - 0.5;
  std::int64_t i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double hi = static_cast<double>(m.size[static_cast<std::size_t>(a)] - 1);
    const double x = std::clamp(c[a], 0.0, hi);
    i0[a] = std::min(static_cast<std::int64_t>(std::floor(x)), static_cast<std::int64_t>(hi));
    f[a] = x - static_cast<double>(i0[a]);
  }
  Stencil st;
  for (int corner = 0; corner < 8; ++corner) {
    std::uint32_t q[3];
    double wc = 1.0;
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      const int bit = (corner >> a) & 1;
      const std::int64_t qi = i0[a] + bit;
      if (qi >= static_cast<std::int64_t>(m.size[static_cast<std::size_t>(a)])) inside = false;
      q[a] = static_cast<std::uint32_t>(std::min<std::int64_t>(qi, m.size[static_cast<std::size_t>(a)] - 1));
      wc *= bit ? f[a] : 1.0 - f[a];
    }
    if (!inside || wc == 0.0) continue;
    st.index[static_cast<std::size_t>(st.count)] = m.index(q[0], q[1], q[2]);
    st.weight[static_cast<std::size_t>(st.count)] = wc;
    ++st.count;
  }
  return st;
}

// The field's average over the stencil's corners that `use` keeps; false (out untouched) if none.
template <class Use, class Get, class T>
bool average(const Stencil& st, Use&& use, Get&& get, T& out) {
  T sum{};
  double w = 0.0;
  for (int i = 0; i < st.count; ++i) {
    const std::size_t idx = st.index[static_cast<std::size_t>(i)];
    if (!use(idx)) continue;
    const double wc = st.weight[static_cast<std::size_t>(i)];
    sum += wc * get(idx);
    w += wc;
  }
  if (w <= 0.0) return false;
  out = sum / w;
  return true;
}

}  // namespace

Status validate(const GatherSettings& s) {
  if (s.substeps < 1 || s.substeps > 64)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: substeps: {} (must be in [1, 64])", s.substeps);
  if (!std::isfinite(s.low_density_below) || s.low_density_below < 0.0)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: low_density_below: {} (must be finite and >= 0)",
                      s.low_density_below);
  if (!std::isfinite(s.low_density_blend) || s.low_density_blend < 0.0)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: low_density_blend: {} (must be finite and >= 0)",
                      s.low_density_blend);
  if (s.cube_subcells < 1 || s.cube_subcells > 16)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: cube_subcells: {} (must be in 1..16)", s.cube_subcells);
  if (s.phase_subcells < 1 || s.phase_subcells > 64)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: phase_subcells: {} (must be in 1..64)", s.phase_subcells);
  if (!(s.agree_tolerance > 0.0 && s.agree_tolerance < 1.0))
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: agree_tolerance: {} (must be in (0, 1))", s.agree_tolerance);
  return {};
}

double low_density_weight(const GatherSettings& s, double tau) {
  if (tau <= s.low_density_below) return 1.0;
  if (s.low_density_blend <= 0.0) return 0.0;
  return std::clamp(1.0 - (tau - s.low_density_below) / s.low_density_blend, 0.0, 1.0);
}

namespace {

double smallest_edge(const CloudMedium& m) { return std::min({m.spacing_m.x, m.spacing_m.y, m.spacing_m.z}); }

// The low-density weight of voxel v (0 where the segments are off or the voxel is empty).
double voxel_weight(const CloudMedium& m, const GatherSettings& s, double h_min, std::size_t v) {
  const double kappa = m.extinction[v];
  if (!s.low_density || kappa <= 0.0) return 0.0;
  return low_density_weight(s, kappa * h_min);
}

}  // namespace

std::vector<LowDensitySegment> low_density_segments(const CloudMedium& m, const glm::dvec3& origin, const glm::dvec3& dir,
                                                    double t_max, const GatherSettings& s) {
  std::vector<LowDensitySegment> out;
  if (!s.low_density) return out;
  const double h_min = smallest_edge(m);
  // Per segment, its voxels' (t0, t1, kappa) until it closes, to place the centre at half of D.
  struct Piece {
    double t0, t1, kappa;
  };
  std::vector<Piece> run;
  const auto close = [&] {
    if (run.empty()) return;
    LowDensitySegment seg;
    seg.t0 = run.front().t0;
    seg.t1 = run.back().t1;
    for (const Piece& p : run) seg.optical_depth += p.kappa * (p.t1 - p.t0);
    const double half = 0.5 * seg.optical_depth;
    double acc = 0.0, t_mid = seg.t1;
    for (const Piece& p : run) {
      const double d = p.kappa * (p.t1 - p.t0);
      if (acc + d >= half) {
        t_mid = p.t0 + (half - acc) / p.kappa;
        break;
      }
      acc += d;
    }
    seg.centre = origin + dir * t_mid;
    out.push_back(seg);
    run.clear();
  };
  traverse_grid(m, origin, dir, t_max, [&](std::size_t v, double t0, double t1) {
    // A visit of zero length (the ray through a voxel edge or corner) neither extends nor closes a
    // run: in float (the GL pass) such visits fall elsewhere than in double.
    if (t1 <= t0) return true;
    if (voxel_weight(m, s, h_min, v) > 0.0)
      run.push_back({t0, t1, static_cast<double>(m.extinction[v])});
    else
      close();
    return true;
  });
  close();
  return out;
}

GatherFields gather_fields(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake) {
  GatherFields f;
  f.medium = &m;
  f.sun_travel = l.sun_travel;
  f.sun_transmittance = bake.incident.sun_transmittance;
  f.dense = bake.dense;
  f.channels[0] = {l.sun_irradiance, bake.i0, bake.flux, bake.incident.sky_mean, bake.incident.sky_flux};
  f.channel_count = 1;
  return f;
}

RayGather gather_ray(const GatherFields& f, const glm::dvec3& origin, const glm::dvec3& dir, double t_max,
                     const GatherSettings& s, std::span<const SegmentSource> segments) {
  const CloudMedium& m = *f.medium;
  const std::uint32_t nc = f.channel_count;
  RayGather out;
  double box_t0 = 0.0, box_t1 = 0.0;
  if (!clip_to_box(m, origin, dir, t_max, box_t0, box_t1)) return out;
  out.entry_t = box_t0;
  const glm::dvec3 towards_camera = -dir;
  const double phase_sun = hg_phase(m.g, glm::dot(f.sun_travel, towards_camera));
  const auto all = [](std::size_t) { return true; };
  const auto dense = [&](std::size_t i) { return f.dense[i] != 0; };
  double T = 1.0;
  std::array<double, 3>& L = out.radiance;
  const bool thin_segments = s.low_density && !segments.empty();
  const double h_min = smallest_edge(m);
  // The segment the walk is in (low_density_segments' runs, counted the same way).
  std::size_t next_segment = 0;
  bool in_run = false;
  traverse_grid(m, origin, dir, t_max, [&](std::size_t v, double t0, double t1) {
    // Zero-length visits add nothing and leave the run as it is (low_density_segments' rule).
    if (t1 <= t0) return true;
    const double kappa = m.extinction[v];
    double w = thin_segments ? voxel_weight(m, s, h_min, v) : 0.0;
    const SegmentSource* thin = nullptr;
    if (w > 0.0) {
      if (!in_run) ++next_segment;
      in_run = true;
      if (next_segment <= segments.size()) thin = &segments[next_segment - 1];
      else w = 0.0;
    } else {
      in_run = false;
    }
    if (kappa <= 0.0) return true;
    const double dt = (t1 - t0) / s.substeps;
    const double piece = std::exp(-kappa * dt);
    for (std::uint32_t k = 0; k < s.substeps; ++k) {
      const glm::dvec3 p = origin + dir * (t0 + (k + 0.5) * dt);
      const Stencil st = stencil_at(m, p);
      // J: the sun's exact single scattering; Jd: what the low-density solution replaces.
      std::array<double, 3> J{}, Jd{};
      if (s.single_scattering) {
        double Ts = 0.0;
        average(st, all, [&](std::size_t i) { return static_cast<double>(f.sun_transmittance[i]); }, Ts);
        for (std::uint32_t c = 0; c < nc; ++c) {
          const GatherChannel& ch = f.channels[c];
          double R0 = 0.0;
          glm::dvec3 R1(0.0);
          average(st, all, [&](std::size_t i) { return static_cast<double>(ch.sky_mean[i]); }, R0);
          average(st, all, [&](std::size_t i) { return glm::dvec3(ch.sky_flux[i]); }, R1);
          J[c] += phase_sun * ch.sun_irradiance * Ts;
          Jd[c] += std::max(0.0, R0 + 3.0 * m.g * glm::dot(R1, towards_camera));
        }
      }
      if (s.diffusion && f.dense[v]) {
        for (std::uint32_t c = 0; c < nc; ++c) {
          const GatherChannel& ch = f.channels[c];
          double I0 = 0.0;
          glm::dvec3 flux(0.0);
          average(st, dense, [&](std::size_t i) { return static_cast<double>(ch.i0[i]); }, I0);
          if (s.diffusion_first_moment) average(st, dense, [&](std::size_t i) { return glm::dvec3(ch.flux[i]); }, flux);
          Jd[c] += std::max(0.0, I0 + 3.0 * m.g * glm::dot(flux, towards_camera));
        }
      }
      // a kappa J integrated against the transmittance over the piece: a J T (1 - e^{-kappa dt});
      // the segment's source already holds its albedo powers.
      for (std::uint32_t c = 0; c < nc; ++c) {
        double source = m.albedo * (J[c] + (1.0 - w) * Jd[c]);
        if (thin != nullptr) source += w * (*thin)[c];
        L[c] += source * T * (1.0 - piece);
      }
      T *= piece;
    }
    return true;
  });
  out.transmittance = T;
  return out;
}

Result<std::vector<double>> segment_convolutions(const GatherFields& f, const CloudLighting& l, const LowDensitySegment& seg,
                                                 const glm::dvec3& dir, const GatherSettings& s) {
  ViewingCubeSettings cs;
  cs.subcells = s.cube_subcells;
  cs.gather = s;
  cs.gather.low_density = false;
  cs.gather.sky_background = true;
  auto cube = render_viewing_cube(f, l, seg.centre, cs);
  if (!cube.ok()) return cube.error();
  LowDensitySettings ls;
  ls.subcells = s.phase_subcells;
  return convolved_cube(*cube, f.medium->g, -dir, low_density_orders(seg.optical_depth, ls), s.phase_subcells);
}

double sun_transmittance_at(const GatherFields& f, const glm::dvec3& p) {
  double Ts = 0.0;
  average(stencil_at(*f.medium, p), [](std::size_t) { return true; },
          [&](std::size_t i) { return static_cast<double>(f.sun_transmittance[i]); }, Ts);
  return Ts;
}

double segment_source(const GatherFields& f, const LowDensitySegment& seg, const glm::dvec3& dir, std::span<const double> conv) {
  const CloudMedium& m = *f.medium;
  const double D = seg.optical_depth;
  const std::size_t orders = std::min(low_density_orders(D), conv.size());
  if (orders == 0) return 0.0;
  auto q = poisson_weights(D, orders);
  if (!q.ok()) return 0.0;
  const double sun = f.channels[0].sun_irradiance * sun_transmittance_at(f, seg.centre);
  const double mu = std::clamp(glm::dot(f.sun_travel, -dir), -1.0, 1.0);
  double V = 0.0, ai = 1.0;
  for (std::size_t i = 1; i <= orders; ++i) {
    ai *= m.albedo;
    double c = conv[i - 1];
    if (i >= 2) c += hg_phase(std::pow(m.g, static_cast<double>(i)), mu) * sun;
    V += (*q)[i] * ai * c;
  }
  return V / -std::expm1(-D);
}

namespace {

// Per pixel of gather_cloud: its ray's segments and their convolutions once known.
struct PixelSegments {
  std::vector<LowDensitySegment> segments;
  std::vector<std::vector<double>> conv;
  bool known = false;
  bool exact = false;
};

// A block of the pixel hierarchy: the closed pixel rectangle [x0, x1] x [y0, y1].
struct Block {
  std::uint32_t x0, x1, y0, y1;
};

// The segment of p whose centre is nearest to `centre` and within `radius` (-1: none). Segments
// are matched by place, not by index: a ray that clips a dense voxel splits a thin run in two
// where its neighbours see one.
int match(const PixelSegments& p, const glm::dvec3& centre, double radius) {
  int best = -1;
  double best_d = radius;
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    const double d = glm::length(p.segments[k].centre - centre);
    if (d <= best_d) {
      best = static_cast<int>(k);
      best_d = d;
    }
  }
  return best;
}

// Corners agree: every segment of each corner has a match at every other corner, and the matched
// convolutions are within the relative tolerance in every order both hold.
bool corners_agree(const std::array<const PixelSegments*, 4>& c, double tol, double radius) {
  for (const PixelSegments* a : c)
    for (std::size_t k = 0; k < a->segments.size(); ++k)
      for (const PixelSegments* b : c) {
        if (a == b) continue;
        const int j = match(*b, a->segments[k].centre, radius);
        if (j < 0) return false;
        const std::vector<double>& x = a->conv[k];
        const std::vector<double>& y = b->conv[static_cast<std::size_t>(j)];
        for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
          if (std::abs(x[i] - y[i]) > tol * std::max(std::abs(x[i]), std::abs(y[i]))) return false;
      }
  return true;
}

// Axis coordinates of the coarsest level: every 8th pixel and the last one.
std::vector<std::uint32_t> lattice(std::uint32_t n) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < n; i += 8) v.push_back(i);
  if (v.back() != n - 1) v.push_back(n - 1);
  return v;
}

}  // namespace

Result<CloudImage> gather_cloud(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake, const CloudCamera& camera,
                                const GatherSettings& s, const jobs::ParallelFor& parallel, GatherStats* stats) {
  BRUME_TRY(validate(m));
  BRUME_TRY(validate(l));
  BRUME_TRY(validate(camera));
  BRUME_TRY(validate(s));
  const std::size_t n = m.voxel_count();
  if (bake.i0.size() != n || bake.flux.size() != n || bake.dense.size() != n || bake.incident.sun_transmittance.size() != n ||
      bake.incident.sky_mean.size() != n || bake.incident.sky_flux.size() != n)
    return make_error(code(CloudsErrc::invalid_settings), "cloud gather: the bake has {} voxels, the medium {}", bake.i0.size(), n);
  CloudImage img;
  const std::uint32_t W = camera.width, H = camera.height;
  img.width = W;
  img.height = H;
  img.radiance.assign(static_cast<std::size_t>(W) * H, 0.0f);
  img.transmittance.assign(img.radiance.size(), 1.0f);
  const GatherFields fields = gather_fields(m, l, bake);
  const double far = 1e12;

  // The low-density segments per pixel and their convolutions, exact or interpolated.
  std::vector<PixelSegments> ld(s.low_density ? img.radiance.size() : 0);
  GatherStats st;
  if (s.low_density) {
    const auto at = [&](std::uint32_t x, std::uint32_t y) -> PixelSegments& { return ld[static_cast<std::size_t>(y) * W + x]; };
    parallel(H, 1, [&](std::uint32_t y0, std::uint32_t y1) {
      for (std::uint32_t y = y0; y < y1; ++y)
        for (std::uint32_t x = 0; x < W; ++x)
          at(x, y).segments = low_density_segments(m, camera.position_m, pixel_direction(camera, x, y), far, s);
    });
    std::vector<std::uint8_t> wanted(ld.size(), 0);
    std::atomic<bool> failed{false};
    // Evaluates every wanted pixel not yet exact; rows in parallel, each pixel by one thread.
    const auto evaluate_wanted = [&] {
      parallel(H, 1, [&](std::uint32_t y0, std::uint32_t y1) {
        for (std::uint32_t y = y0; y < y1; ++y)
          for (std::uint32_t x = 0; x < W; ++x) {
            PixelSegments& p = at(x, y);
            if (!wanted[static_cast<std::size_t>(y) * W + x] || p.exact) continue;
            const glm::dvec3 dir = pixel_direction(camera, x, y);
            p.conv.clear();
            for (const LowDensitySegment& seg : p.segments) {
              auto c = segment_convolutions(fields, l, seg, dir, s);
              if (!c.ok()) {
                failed.store(true);
                return;
              }
              p.conv.push_back(std::move(*c));
            }
            p.known = p.exact = true;
          }
      });
    };
    if (!s.hierarchical) {
      std::fill(wanted.begin(), wanted.end(), std::uint8_t{1});
      evaluate_wanted();
    } else {
      // Segments of neighbouring pixels are the same stretch of cloud when their centres are
      // within two voxel diagonals.
      const double radius = 2.0 * glm::length(m.spacing_m);
      const std::vector<std::uint32_t> xs = lattice(W), ys = lattice(H);
      for (std::uint32_t y : ys)
        for (std::uint32_t x : xs) wanted[static_cast<std::size_t>(y) * W + x] = 1;
      evaluate_wanted();
      std::vector<Block> blocks, agreeing;
      for (std::size_t j = 0; j + 1 < ys.size(); ++j)
        for (std::size_t i = 0; i + 1 < xs.size(); ++i) blocks.push_back({xs[i], xs[i + 1], ys[j], ys[j + 1]});
      if (xs.size() == 1 || ys.size() == 1) blocks.push_back({0, xs.back(), 0, ys.back()});
      while (!blocks.empty() && !failed.load()) {
        std::vector<Block> finer;
        for (const Block& b : blocks) {
          if (b.x1 - b.x0 <= 1 && b.y1 - b.y0 <= 1) continue;
          if (corners_agree({&at(b.x0, b.y0), &at(b.x1, b.y0), &at(b.x0, b.y1), &at(b.x1, b.y1)}, s.agree_tolerance, radius)) {
            agreeing.push_back(b);
            continue;
          }
          const std::uint32_t mx = b.x1 - b.x0 > 1 ? (b.x0 + b.x1) / 2 : b.x0;
          const std::uint32_t my = b.y1 - b.y0 > 1 ? (b.y0 + b.y1) / 2 : b.y0;
          for (std::uint32_t y : {b.y0, my, b.y1})
            for (std::uint32_t x : {b.x0, mx, b.x1}) wanted[static_cast<std::size_t>(y) * W + x] = 1;
          for (const Block& c : {Block{b.x0, mx, b.y0, my}, Block{mx, b.x1, b.y0, my}, Block{b.x0, mx, my, b.y1},
                                 Block{mx, b.x1, my, b.y1}})
            if (c.x1 > c.x0 || c.y1 > c.y0) finer.push_back(c);
        }
        evaluate_wanted();
        blocks = std::move(finer);
      }
      // Bilinear inside each agreeing block, in one fixed order (a pixel on an edge shared by two
      // blocks takes the first's value); a pixel whose segments differ from the corners' is
      // evaluated instead.
      for (const Block& b : agreeing) {
        const std::array<const PixelSegments*, 4> c = {&at(b.x0, b.y0), &at(b.x1, b.y0), &at(b.x0, b.y1), &at(b.x1, b.y1)};
        for (std::uint32_t y = b.y0; y <= b.y1; ++y)
          for (std::uint32_t x = b.x0; x <= b.x1; ++x) {
            PixelSegments& p = at(x, y);
            if (p.known) continue;
            // Per segment of the pixel, the matching segment of each corner.
            const std::size_t count = p.segments.size();
            std::vector<std::array<std::size_t, 4>> from(count);
            bool fits = true;
            for (std::size_t k = 0; fits && k < count; ++k) {
              const std::size_t orders = low_density_orders(p.segments[k].optical_depth);
              for (std::size_t q = 0; fits && q < 4; ++q) {
                const int j = match(*c[q], p.segments[k].centre, radius);
                fits = j >= 0 && c[q]->conv[static_cast<std::size_t>(j)].size() >= orders;
                if (fits) from[k][q] = static_cast<std::size_t>(j);
              }
            }
            if (!fits) {
              wanted[static_cast<std::size_t>(y) * W + x] = 1;
              continue;
            }
            const double fx = b.x1 > b.x0 ? double(x - b.x0) / double(b.x1 - b.x0) : 0.0;
            const double fy = b.y1 > b.y0 ? double(y - b.y0) / double(b.y1 - b.y0) : 0.0;
            const double wc[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
            p.conv.assign(count, {});
            for (std::size_t k = 0; k < count; ++k) {
              const std::size_t orders = low_density_orders(p.segments[k].optical_depth);
              p.conv[k].assign(orders, 0.0);
              for (std::size_t i = 0; i < orders; ++i)
                for (std::size_t q = 0; q < 4; ++q) p.conv[k][i] += wc[q] * c[q]->conv[from[k][q]][i];
            }
            p.known = true;
          }
      }
      for (std::size_t i = 0; i < ld.size(); ++i)
        if (!ld[i].known) wanted[i] = 1;
      evaluate_wanted();
    }
    if (failed.load()) return make_error(code(CloudsErrc::invalid_settings), "cloud gather: a viewing cube failed");
    for (const PixelSegments& p : ld) {
      st.segments += p.segments.size();
      if (p.segments.empty()) continue;
      if (p.exact) ++st.exact_pixels;
      else ++st.interpolated_pixels;
    }
  }
  if (stats != nullptr) *stats = st;

  parallel(H, 1, [&](std::uint32_t y0, std::uint32_t y1) {
    std::vector<SegmentSource> sources;
    for (std::uint32_t y = y0; y < y1; ++y) {
      for (std::uint32_t x = 0; x < W; ++x) {
        const glm::dvec3 dir = pixel_direction(camera, x, y);
        sources.clear();
        if (s.low_density) {
          const PixelSegments& p = ld[static_cast<std::size_t>(y) * W + x];
          for (std::size_t k = 0; k < p.segments.size(); ++k)
            sources.push_back({segment_source(fields, p.segments[k], dir, p.conv[k]), 0.0, 0.0});
        }
        const RayGather r = gather_ray(fields, camera.position_m, dir, far, s, sources);
        double L = r.radiance[0];
        if (s.sky_background) L += r.transmittance * sky_radiance(l, dir);
        const std::size_t px = static_cast<std::size_t>(y) * camera.width + x;
        img.radiance[px] = static_cast<float>(L);
        img.transmittance[px] = static_cast<float>(r.transmittance);
      }
    }
  });
  return img;
}

}  // namespace brume::clouds

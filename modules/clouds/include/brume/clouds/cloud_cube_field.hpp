// The viewing cubes of the low-density segments, precomputed at bake time (Max et al. 2004, step 5).
//
// The CPU gather renders a viewing cube (96 bins, cloud_viewing_cube.hpp) at every segment's
// optical-depth midpoint and convolves it with HG(g^i) for every order i: ~2 ms per segment, far
// too slow for a frame. The field renders the cubes once per bake on a coarse lattice of probes
// and keeps each as its real spherical-harmonic projection up to band L. Two facts make the frame
// cheap then:
//   - HG is diagonal in SH (Funk-Hecke): convolving with HG(g^i) scales band l by (g^i)^l, so
//     C_i(w) = sum_lm g^{il} c_lm Y_lm(w);
//   - the Poisson sum over all orders is then closed per band:
//       sum_{i>=1} q_i a^i g^{il} = e^{-D} (e^{a D g^l} - 1),
//     so the cube part of a segment's light is sum_l h_l B_l(w) with B_l = sum_m c_lm Y_lm(w), no
//     order loop and no truncation.
// Per pixel and segment the frame interpolates the probes' coefficients trilinearly at the
// segment's centre (the probe lattice's cells, clamped at the box like the voxel fields) and
// evaluates (L+1)^2 harmonics in the view direction. The sun's orders i >= 2 stay exact per
// segment (the sun is a delta, not in the cube), as in segment_source.
//
// The approximation against the CPU gather's per-pixel cubes: (1) the cube is taken at the probes
// and interpolated instead of at the segment's centre; (2) the binned cube is cut at band L (its
// convolution with HG(g) keeps bands above L at weight g^l: 0.44 at l = 5 for g = 0.85, so the
// first order loses detail the bins had); (3) the cube part is clamped at 0 (a cut series can ring
// below it). tests/unit/clouds/cube_field_test.cpp measures the image error it makes.
//
// Only probes whose trilinear support (one probe spacing around them) touches a thin voxel (kappa >
// 0 and low-density weight > 0) are rendered: a segment's centre lies in a thin voxel, so the
// others are never read; they hold 0.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_low_density.hpp"
#include "brume/jobs/parallel_for.hpp"

namespace brume::clouds {

inline constexpr int kMaxCubeFieldBands = 6;
// Segments per view ray the frame's gather evaluates (clouds_gather.frag holds them in an array);
// later ones are marched as dense, on GL and on the null device alike.
inline constexpr std::size_t kMaxFrameSegments = 16;

struct CubeFieldSettings {
  // Voxels per probe spacing along each axis, 1..32 (probes: ceil(size / stride) per axis); raised
  // until the lattice has at most max_probes probes (0: no limit). The defaults give the 16 x 8 x 12
  // test cloud stride 2 (192 probes) and the cloudscape's 100 x 80 x 60 stride 8 (1040 probes, ~2 s
  // of a bake on 2 loaded cores; stride 4: 7500 probes, ~18 s): the bake's time is the budget.
  int probe_stride = 2;
  std::uint32_t max_probes = 1500;
  int cube_subcells = 1;  // rays per bin side of each probe's cube, 1..16
  int bands = 4;          // SH band limit L, 0..kMaxCubeFieldBands ((L+1)^2 coefficients per channel)
};

[[nodiscard]] Status validate(const CubeFieldSettings& s);

struct CubeField {
  std::array<std::uint32_t, 3> size{0, 0, 0};  // probes
  glm::dvec3 origin_m{0.0};                     // the cloud's box minimum corner
  glm::dvec3 spacing_m{1.0};                    // probe p sits at origin + (p + 0.5) spacing
  int bands = 0;
  std::uint32_t stride = 1;  // the probe stride used (voxels)
  // Per probe (x fastest), per coefficient k = l (l + 1) + m, per channel: 3 floats.
  std::vector<float> coefficients;
  std::uint64_t probes_rendered = 0;
  double build_ms = 0.0;

  [[nodiscard]] bool empty() const { return coefficients.empty(); }
  [[nodiscard]] std::size_t coefficient_count() const {
    return static_cast<std::size_t>((bands + 1) * (bands + 1));
  }
  [[nodiscard]] std::size_t probe_count() const { return std::size_t{size[0]} * size[1] * size[2]; }
};

// Real orthonormal spherical harmonics Y_k, k = l (l + 1) + m, l = 0..bands, at the unit vector w
// (out holds (bands + 1)^2 values; the same recurrence as clouds_gather.frag).
void real_sh(const glm::dvec3& w, int bands, std::span<double> out);

// c_k = sum_j L_j int_{bin j} Y_k(w) dw: the exact projection of the binned cube (the bin integrals
// by Gauss-Legendre quadrature on the face plane, computed once).
[[nodiscard]] std::vector<double> project_cube(const ViewingCube& cube, int bands);

// sum_l h_l sum_m c_lm Y_lm(travel) / (1 - e^{-D}) with h_l = e^{-D} (e^{a D g^l} - 1): the cube
// part of a segment's source per unit scattering probability (unclamped). D > 0.
[[nodiscard]] double cube_part_per_scatter(std::span<const double> coefficients, int bands, double optical_depth,
                                           double albedo, double g, const glm::dvec3& travel);

// Renders the needed probes' cubes (render_viewing_cube_channels, the dense gather of `f` and
// the sky of lighting[c] behind) and projects them. `gather`: which voxels are thin
// (low_density_below, low_density_blend) and the march the cubes' rays make (substeps, terms).
// Probes in parallel, each on one thread: bit-identical for every thread count.
[[nodiscard]] Result<CubeField> build_cube_field(const GatherFields& f, std::span<const CloudLighting> lighting,
                                                 const GatherSettings& gather, const CubeFieldSettings& s,
                                                 const jobs::ParallelFor& parallel = {});

// The coefficients of channel c trilinearly interpolated at p (the probe cells, clamped at the box).
[[nodiscard]] std::vector<double> field_coefficients_at(const CubeField& field, std::uint32_t channel, const glm::dvec3& p);

// A segment's source V / (1 - e^{-D}) per channel from the field (the counterpart of
// segment_convolutions + segment_source): max(0, cube part) plus the sun's orders 2..
// low_density_orders(D) at T_s of the segment's centre.
[[nodiscard]] SegmentSource field_segment_source(const CubeField& field, const GatherFields& f, const LowDensitySegment& seg,
                                                 const glm::dvec3& dir);

// The field as one rgba32f 3-D texture for clouds_gather.frag: coefficient k's probes side by side
// along x at x offset k * size.x (rgb: the channels, a: 0), so the texture is
// (size.x * (L+1)^2) x size.y x size.z; an empty field is one zero texel.
[[nodiscard]] std::vector<float> cube_field_texels(const CubeField& field);
[[nodiscard]] std::array<std::uint32_t, 3> cube_field_texture_size(const CubeField& field);

}  // namespace brume::clouds

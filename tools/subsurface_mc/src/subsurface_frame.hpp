// The shared subsurface cases as frames on the null device: the 10 mm sphere and the 60 mm slab
// (subsurface_cases.hpp) as SceneData, rendered through the Renderer with one technique module
// (SslpvModule with an LpvVolume around the object, or TranslucentBrdfModule with none), and the
// outgoing radiance of the object's pixels read back as pi L per polar-angle bin or over the slab's
// centre. Lengths in metres here; the cases' mm figures are converted once.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/translucent_brdf/brdf_sss_terms.hpp"

namespace brume::subsurface_cases {

enum class Object { sphere, slab };

// SSLPV: resolution cells per axis and propagation steps (the module's parameters); BRDF-SSS: the
// Eq. 4 weights that select the term(s).
struct Technique {
  enum class Kind { sslpv, brdf_sss } kind = Kind::sslpv;
  int resolution = 32;
  int steps = 32;
  translucent_brdf::BrdfSssWeights weights{};
  std::string label;
  // Further module parameters (NAME, VALUE) as the sandbox's --set takes them; those whose name
  // starts with the module's name and a dot are set on it, the others ignored.
  std::vector<std::pair<std::string, std::string>> parameters;
};

struct FrameSettings {
  std::uint32_t size = 192;        // square frames, pixels
  std::uint32_t worker_threads = 1;
};

// pi L per bin (RGB), the number of pixels that went into it (0: no pixel saw the bin within the
// exit cone), for the sphere; one entry (the central disc) for the slab.
struct Readout {
  std::vector<std::array<double, 3>> pi_radiance;
  std::vector<std::uint32_t> pixels;
};

// How the readout works, for the reports.
[[nodiscard]] std::string readout_method();

// The directions the sphere is seen from: polar angles (deg) from +z in the x-z plane.
inline constexpr std::array<double, 5> kSphereViewsDeg = {0.0, 45.0, 90.0, 135.0, 180.0};
// The slab is seen from 20 deg off its normal; pixels whose surface point lies within this radius
// of the centre (far from the edges next to the 6 mm diffusion length) are averaged.
inline constexpr double kSlabViewDeg = 20.0;
inline constexpr double kSlabDiscRadiusMm = 20.0;
inline constexpr double kSlabHalfWidthMm = 100.0, kSlabThicknessMm = 60.0;

// Renders `object` of material `preset` with `technique` and reads it out. For SSLPV the module's
// contribution is the frame with it on less the frame with sslpv.enabled off (the core's own
// lighting of the same pixels); BRDF-SSS's compose writes its weighted terms itself.
[[nodiscard]] Result<Readout> render_case(Object object, const std::string& preset, const Technique& technique,
                                          const FrameSettings& frame);

}  // namespace brume::subsurface_cases

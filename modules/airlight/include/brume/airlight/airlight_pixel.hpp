// One pixel of the airlight model for any number of point lights: L = e^{−κt d_vp} Lp + La (Eq. 2), per RGB channel.
#pragma once

#include <array>
#include <span>

#include "brume/airlight/airlight_params.hpp"
#include "brume/airlight/airlight_tables.hpp"
#include "brume/math/types.hpp"

namespace brume::airlight {

struct PointLightSample {
  math::DVec3 position{0.0};               // m, world
  std::array<double, 3> intensity{1, 1, 1};  // W/sr per channel
};

struct PixelInput {
  math::DVec3 eye{0.0};
  math::DVec3 view_dir{0, 0, -1};  // unit
  bool hit = false;                // false: the ray runs to infinity, no surface term
  double depth = 0.0;              // d_vp along view_dir, m (when hit)
  math::DVec3 normal{0, 0, 1};     // unit, at the hit point
  std::array<double, 3> kd{0, 0, 0};
  std::array<double, 3> ks{0, 0, 0};
  double phong_n = 1.0;
};

struct Medium {
  std::array<double, 3> kt{0, 0, 0};      // extinction, 1/m
  std::array<double, 3> albedo{1, 1, 1};  // scattering / extinction (the paper: 1); scales La and Lp,a
  AirlightPhase phase;
};


// CPU reference in double: La from airlight_exact, Lp,a from surface_airlight_exact.
[[nodiscard]] std::array<double, 3> pixel_radiance_exact(const PixelInput& px, const Medium& m,
                                                         std::span<const PointLightSample> lights);
// The same through the tables in float (the GL path's arithmetic).
[[nodiscard]] std::array<float, 3> pixel_radiance_tabulated(const PixelInput& px, const Medium& m,
                                                            std::span<const PointLightSample> lights,
                                                            const AirlightTables& tables);

// The frame's two contributions of the same model, in the same float arithmetic, as the composition
// order splits it (pixel_radiance_tabulated = e^{−κt d_vp} (Lp,d + surface) + in-scatter, with Lp,d
// from the core's lighting):
// albedo · Lp,a summed over lights (the surfaces stage; 0 where nothing was hit).
[[nodiscard]] std::array<float, 3> pixel_surface_airlight_tabulated(const PixelInput& px, const Medium& m,
                                                                    std::span<const PointLightSample> lights,
                                                                    const AirlightTables& tables);
// albedo · La summed over lights along the view ray (the media stage's in-scatter).
[[nodiscard]] std::array<float, 3> pixel_inscatter_tabulated(const PixelInput& px, const Medium& m,
                                                             std::span<const PointLightSample> lights,
                                                             const AirlightTables& tables);

}  // namespace brume::airlight

// Point-light injection of RSM texels into a grid.
#include "brume/sslpv/lpv_injection.hpp"

#include <cmath>

#include "brume/sslpv/interface_optics.hpp"
#include "brume/sslpv/sslpv_error.hpp"

namespace brume::sslpv {
namespace {

bool finite(Dir3 a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

Status check_inputs(GridPlacement pl, Dir3 light, double eta, std::span<const RsmTexel> texels) {
  if (!finite(pl.origin) || !std::isfinite(pl.cell_size) || pl.cell_size <= 0.0)
    return make_error(SslpvErrc::bad_grid, "inject_point_light: placement origin ({}, {}, {}) / cell_size {} not valid",
                      pl.origin.x, pl.origin.y, pl.origin.z, pl.cell_size);
  if (!finite(light))
    return make_error(SslpvErrc::bad_interface, "inject_point_light: light position is not finite");
  if (!std::isfinite(eta) || eta <= 0.0)
    return make_error(SslpvErrc::bad_interface, "inject_point_light: eta = {} is not finite and > 0", eta);
  for (std::size_t i = 0; i < texels.size(); ++i) {
    const RsmTexel& t = texels[i];
    const double nn = t.normal.x * t.normal.x + t.normal.y * t.normal.y + t.normal.z * t.normal.z;
    if (!finite(t.position) || !std::isfinite(t.flux) || t.flux < 0.0)
      return make_error(SslpvErrc::bad_interface, "inject_point_light: texels[{}]: position or flux {} not valid", i,
                        t.flux);
    if (!finite(t.normal) || std::fabs(nn - 1.0) > 1e-3)
      return make_error(SslpvErrc::bad_interface, "inject_point_light: texels[{}]: normal is not a unit vector", i);
  }
  return {};
}

}  // namespace

Result<InjectionStats> inject_point_light(LpvGrid& grid, GridPlacement pl, Dir3 light, double eta,
                                          std::span<const RsmTexel> texels) {
  BRUME_TRY(check_inputs(pl, light, eta, texels));
  const GridDims d = grid.dims();
  InjectionStats st;
  for (const RsmTexel& t : texels) {
    const double gx = (t.position.x - pl.origin.x) / pl.cell_size;
    const double gy = (t.position.y - pl.origin.y) / pl.cell_size;
    const double gz = (t.position.z - pl.origin.z) / pl.cell_size;
    if (!(gx >= 0.0 && gy >= 0.0 && gz >= 0.0 && gx < d.nx && gy < d.ny && gz < d.nz)) {
      ++st.outside_grid;
      continue;
    }
    Dir3 w{t.position.x - light.x, t.position.y - light.y, t.position.z - light.z};
    const double len = std::sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
    const double cos_i = len > 0.0 ? -(w.x * t.normal.x + w.y * t.normal.y + w.z * t.normal.z) / len : 0.0;
    if (!(cos_i > 0.0)) {
      ++st.facing_away;
      continue;
    }
    w = {w.x / len, w.y / len, w.z / len};
    const auto wt = refract(w, t.normal, eta);
    if (!wt) {  // total internal reflection: nothing enters (T = 0)
      ++st.injected;
      continue;
    }
    const Sh2 c = vpl_sh(t.flux, fresnel_transmittance(cos_i, eta), *wt);
    const auto x = static_cast<std::uint32_t>(gx), y = static_cast<std::uint32_t>(gy), z = static_cast<std::uint32_t>(gz);
    for (int k = 0; k < 4; ++k) grid.at(k, x, y, z) += static_cast<float>(c[k]);
    ++st.injected;
  }
  return st;
}

}  // namespace brume::sslpv

// Medium factors per cell, with the parameter checks.
#include "brume/sslpv/lpv_medium.hpp"

#include <cmath>
#include <string_view>

#include "brume/sslpv/sslpv_error.hpp"

namespace brume::sslpv {
namespace {

Status check_params(MediumParams p, std::string_view where) {
  if (!std::isfinite(p.sigma_t) || p.sigma_t < 0.0)
    return make_error(SslpvErrc::bad_medium, "{}: sigma_t = {} is not finite and >= 0", where, p.sigma_t);
  if (!(p.sigma_s_prime >= 0.0 && p.sigma_s_prime <= 1.0))
    return make_error(SslpvErrc::bad_medium, "{}: sigma_s' = {} is not in [0, 1]", where, p.sigma_s_prime);
  if (!(p.g >= -1.0 && p.g <= 1.0))
    return make_error(SslpvErrc::bad_medium, "{}: g = {} is not in [-1, 1]", where, p.g);
  return {};
}

Status check_cell(double cell_size) {
  if (!std::isfinite(cell_size) || cell_size <= 0.0)
    return make_error(SslpvErrc::bad_medium, "LpvMedium: cell_size = {} is not finite and > 0", cell_size);
  return {};
}

}  // namespace

Result<LpvMedium> LpvMedium::homogeneous(GridDims d, MediumParams p, double cell_size) {
  const std::size_t n = d.cells();
  std::vector<double> st(n, p.sigma_t), ss(n, p.sigma_s_prime), g(n, p.g);
  BRUME_TRY(check_params(p, "LpvMedium::homogeneous"));
  return heterogeneous(d, st, ss, g, cell_size);
}

Result<LpvMedium> LpvMedium::heterogeneous(GridDims d, std::span<const double> sigma_t,
                                           std::span<const double> sigma_s_prime, std::span<const double> g,
                                           double cell_size) {
  BRUME_TRY(validate_dims(d, "LpvMedium"));
  BRUME_TRY(check_cell(cell_size));
  const std::size_t n = d.cells();
  if (sigma_t.size() != n || sigma_s_prime.size() != n || g.size() != n)
    return make_error(SslpvErrc::bad_medium,
                      "LpvMedium::heterogeneous: sigma_t/sigma_s'/g have {}/{}/{} values, the grid has {} cells",
                      sigma_t.size(), sigma_s_prime.size(), g.size(), n);
  LpvMedium m;
  m.band0_ = LpvGrid(d);
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x, ++i) {
        const MediumParams p{sigma_t[i], sigma_s_prime[i], g[i]};
        if (!check_params(p, "").ok())
          return check_params(p, fmt::format("LpvMedium::heterogeneous: cell ({}, {}, {})", x, y, z)).error();
        const double a = std::exp(-p.sigma_t * cell_size);
        m.band0_.at(0, x, y, z) = static_cast<float>(a);
        m.band0_.at(1, x, y, z) = static_cast<float>(a * ((1.0 - p.sigma_s_prime) + p.sigma_s_prime * p.g));
      }
  return m;
}

Status LpvMedium::remove_outside(std::span<const std::uint8_t> occupancy) {
  const GridDims d = dims();
  if (occupancy.size() != d.cells())
    return make_error(SslpvErrc::bad_medium, "LpvMedium::remove_outside: occupancy has {} values, the grid has {} cells",
                      occupancy.size(), d.cells());
  std::size_t i = 0;
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x, ++i)
        if (occupancy[i] == 0) {
          band0_.at(0, x, y, z) = 0.0f;
          band0_.at(1, x, y, z) = 0.0f;
        }
  return {};
}

}  // namespace brume::sslpv

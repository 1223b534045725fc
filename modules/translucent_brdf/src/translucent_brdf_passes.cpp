// Filling the translucent-brdf pass block: each material's dipole coefficients and gather radii, per channel.
#include "brume/translucent_brdf/translucent_brdf_passes.hpp"

#include "brume/translucent_brdf/dipole.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"

namespace brume::translucent_brdf {

Status set_block_material(TranslucentBrdfBlock& block, int index, const scene::TranslucentMaterial& m, int samples) {
  if (index < 0 || index >= BRUME_TBRDF_MAX_MATERIALS)
    return make_error(TranslucentBrdfErrc::bad_material, "translucent material {}: the pass block holds materials 0..{}",
                      index, BRUME_TBRDF_MAX_MATERIALS - 1);
  if (samples < 1 || samples > BRUME_TBRDF_MAX_SAMPLES)
    return make_error(TranslucentBrdfErrc::bad_sample, "translucent-brdf samples = {}: must be in [1, {}]", samples,
                      BRUME_TBRDF_MAX_SAMPLES);
  if (auto st = scene::validate(m); !st) return st.error().with_context(fmt::format("translucent material {}", index));
  const auto mi = static_cast<std::size_t>(index);
  for (int c = 0; c < 3; ++c) {
    const DipoleMaterial d{m.sigma_s_reduced_per_m[c], m.sigma_a_per_m[c], m.ior};
    if (auto st = validate(d); !st)
      return st.error().with_context(fmt::format("translucent material {}, channel {} (sigma_s' {} /m, sigma_a {} /m, ior {})",
                                                 index, c, d.sigma_s_prime, d.sigma_a, d.eta));
    const DipoleCoefficients k = dipole_coefficients(d);
    const double sigma_s = d.sigma_s_prime / (1.0 - static_cast<double>(m.g));
    block.sigma_a_eta[mi][c] = static_cast<float>(d.sigma_a);
    block.sigma_s_g[mi][c] = static_cast<float>(sigma_s);
    block.sigma_tr_fdr[mi][c] = static_cast<float>(k.sigma_tr);
    block.zr[mi][c] = static_cast<float>(k.zr);
    block.zv[mi][c] = static_cast<float>(k.zv);
    block.alpha_prime[mi][c] = static_cast<float>(k.alpha_prime);
    block.rd_total[mi][c] = static_cast<float>(dipole_rd_total(k));
    block.sigma_tr_fdr[mi].w = static_cast<float>(k.fdr);
    for (int s = 0; s < samples; ++s) {
      const double u = (s + 0.5) / samples;
      block.radii[mi * BRUME_TBRDF_MAX_SAMPLES + static_cast<std::size_t>(s)][c] =
          static_cast<float>(dipole_sample_radius(k, u));
    }
  }
  block.sigma_a_eta[mi].w = m.ior;
  block.sigma_s_g[mi].w = m.g;
  return {};
}

}  // namespace brume::translucent_brdf

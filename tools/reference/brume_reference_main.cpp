// brume-reference: one command for every technique's reference tool, `brume-reference <technique> ARGS`.
//
// Each technique's module gives a static library with run_<x>_reference(args, out, err) (args
// without the technique name); this file only dispatches. Exit codes are the subcommand's
// (0 done, 1 evaluation failed, 2 bad input); an unknown technique exits 2 with the list.
#include <iostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "airlight_reference.hpp"
#if defined(BRUME_REFERENCE_WITH_DIFFUSION)
#include "brume/clouds/diffusion_reference.hpp"
#endif
#if defined(BRUME_REFERENCE_WITH_LIGHT_VOLUME)
#include "light_volume_reference.hpp"
#endif
#if defined(BRUME_REFERENCE_WITH_DIPOLE)
#include "dipole_reference.hpp"
#endif

namespace {

struct Technique {
  std::string_view name;
  std::string_view summary;
  int (*run)(std::span<const std::string_view>, std::ostream&, std::ostream&);
};

constexpr Technique kTechniques[] = {
    {"airlight", "analytic airlight (Hong et al. 2007) on a JSON file of rays", brume::airlight::run_airlight_reference},
#if defined(BRUME_REFERENCE_WITH_DIFFUSION)
    {"diffusion", "the clouds' diffusion solver on one problem", brume::clouds::run_diffusion_reference},
#endif
#if defined(BRUME_REFERENCE_WITH_LIGHT_VOLUME)
    {"light-volume", "in-scatter over lit intervals of rays (polygonal light volumes) on a JSON file", brume::light_volumes::run_light_volume_reference},
#endif
#if defined(BRUME_REFERENCE_WITH_DIPOLE)
    {"dipole", "Jensen's dipole Rd(r) and Rd_total per material of a JSON file", brume::translucent_brdf::run_dipole_reference},
#endif
};

void usage(std::ostream& os) {
  os << "usage: brume-reference <technique> ARGS   (brume-reference <technique> --help for its ARGS)\n";
  for (const Technique& t : kTechniques) os << "  " << t.name << ": " << t.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  for (const Technique& t : kTechniques)
    if (args[0] == t.name) return t.run(std::span(args).subspan(1), std::cout, std::cerr);
  std::cerr << "brume-reference: unknown technique '" << args[0] << "'\n";
  usage(std::cerr);
  return 2;
}

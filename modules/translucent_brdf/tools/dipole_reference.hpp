// The dipole subcommand of brume-reference (args without the technique name; exit 0 done, 2 bad input).
#pragma once

#include <ostream>
#include <span>
#include <string_view>

namespace brume::translucent_brdf {

int run_dipole_reference(std::span<const std::string_view> args, std::ostream& out, std::ostream& err);

}  // namespace brume::translucent_brdf
